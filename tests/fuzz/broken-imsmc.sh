#!/bin/sh
# A stand-in for imsmc that breaks the CLI contract in three ways, one per subcommand, for the
# mutation campaign's self-test (campaign_selftest.sh): the campaign must report each.
case "$1" in
  design) echo '{"error":{"code":"bad_spec","field":"law","message":"x"}}'; printf 'one\ntwo\n' >&2; exit 2 ;;
  check) sleep 5; exit 0 ;;
  *) exit 3 ;;
esac

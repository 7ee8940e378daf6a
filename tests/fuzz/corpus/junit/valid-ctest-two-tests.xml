<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="imsmc"
	tests="2"
	failures="0"
	disabled="0"
	skipped="0"
	hostname=""
	time="9"
	timestamp="2026-12-18T01:45:28"
	>
	<testcase name="repo.layers" classname="repo.layers" time="9.50139" status="run">
		<system-out>layers: production, reference, proofs and the oracle's rooms include one way
</system-out>
	</testcase>
	<testcase name="Traceability.OnlyADeclarationResolvesASymbol" classname="Traceability.OnlyADeclarationResolvesASymbol" time="0.140822" status="run">
		<system-out>Using configuration: seed=20261212
imsmc tests: RC_PARAMS="seed=20261212", RapidCheck seed 20261212 (replay a run with the same RC_PARAMS; docs/testing.md)
Note: Google Test filter = Traceability.OnlyADeclarationResolvesASymbol
[==========] Running 1 test from 1 test suite.
[----------] Global test environment set-up.
[----------] 1 test from Traceability
[ RUN      ] Traceability.OnlyADeclarationResolvesASymbol
[       OK ] Traceability.OnlyADeclarationResolvesASymbol (83 ms)
[----------] 1 test from Traceability (83 ms total)

[----------] Global test environment tear-down
[==========] 1 test from 1 test suite ran. (83 ms total)
[  PASSED  ] 1 test.
</system-out>
	</testcase>
</testsuite>

# call_chain.awk -v root=ROOT FILE.ci: from GCC's -fcallgraph-info=su graph of one translation
# unit, the deepest stack chain below the function whose symbol starts with ROOT (the sum of the
# static frames along the worst path) and the functions reached. Prints
#   stack <bytes>
#   reached <symbol>            (every function of this unit on some path, the root included)
#   external <symbol>           (callees outside the unit: no frame size known, e.g. libm)
# A frame that is not "static" (dynamic or bounded) is reported as "unbounded <symbol>".
function sym(title) { sub(/^[^:]*:/, "", title); return title }
function depth(n,    i, best, d) {
  if (n in memo) return memo[n]
  if (n in visiting) { cyclic = 1; return 0 }
  visiting[n] = 1
  reached[n] = 1
  best = 0
  for (i = 1; i <= nout[n]; ++i) {
    d = depth(out[n, i])
    if (d > best) best = d
  }
  delete visiting[n]
  memo[n] = frame[n] + best
  return memo[n]
}
/^node:/ {
  match($0, /title: "[^"]*"/); t = substr($0, RSTART + 8, RLENGTH - 9)
  if (match($0, /[0-9]+ bytes \(static\)/)) frame[t] = substr($0, RSTART, RLENGTH) + 0
  else if ($0 ~ /bytes \(/) { frame[t] = 0; unbounded[t] = 1 }
  else { frame[t] = 0; external[t] = 1 }
  if (root_title == "" && index(t, ":" root) > 0) root_title = t
}
/^edge:/ {
  match($0, /sourcename: "[^"]*"/); s = substr($0, RSTART + 13, RLENGTH - 14)
  match($0, /targetname: "[^"]*"/); d = substr($0, RSTART + 13, RLENGTH - 14)
  if (!((s, d) in seen)) { seen[s, d] = 1; out[s, ++nout[s]] = d }
}
END {
  if (root_title == "") { print "error no function named " root "..."; exit 1 }
  print "stack", depth(root_title)
  for (n in reached) {
    if (n in external) print "external", n
    else if (n in unbounded) print "unbounded", sym(n)
    else print "reached", sym(n)
  }
  if (cyclic) print "recursive"
}

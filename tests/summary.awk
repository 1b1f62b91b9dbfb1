# summary.awk - the closing lines of `make test`: the logs of tests/run.sh
# (plain, then under the sanitizers) added up, each kind apart, then all.
#   awk -f tests/summary.awk LOG...
# Fails when a log lacks its last line or the kinds do not add up to it.
function count(line, what) {
	# "N passed, N failed..." -> N of "passed" or of "failed"
	split(line, w, " ")
	return what == "passed" ? w[1] + 0 : w[3] + 0
}
FNR == 1 { logs++ }
/^# (assertions|golden cases|fuzz targets|runner checks): [0-9]+ passed, [0-9]+ failed/ {
	k = substr($0, 3, index($0, ":") - 3)
	rest = substr($0, index($0, ":") + 2)
	p[k] += count(rest, "passed")
	f[k] += count(rest, "failed")
	kp += count(rest, "passed")
	kf += count(rest, "failed")
}
{ last[logs] = $0 }
END {
	n = split("assertions,golden cases,fuzz targets,runner checks", kind, ",")
	print "# make test, plain and under the sanitizers:"
	for (i = 1; i <= n; i++)
		print "# " kind[i] ": " p[kind[i]] + 0 " passed, " f[kind[i]] + 0 " failed"
	tp = 0
	tf = 0
	ends = 0
	for (i = 1; i <= logs; i++) {
		if (last[i] !~ /^[0-9]+ passed, [0-9]+ failed$/)
			continue
		ends++
		tp += count(last[i], "passed")
		tf += count(last[i], "failed")
	}
	if (ends != logs || tp != kp || tf != kf) {
		print "FAIL make test: the logs do not add up (" ends " of " logs \
		      " ended with a count; kinds " kp " passed, " kf " failed)"
		tf++
	}
	print tp " passed, " tf " failed"
	exit tf > 0
}

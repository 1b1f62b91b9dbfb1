#!/bin/sh
# selftest.sh - the test runner's own tests: tests/run.sh on a scratch tree
# of unit "binaries" and golden cases that pass, fail, crash and hang.
#   sh tests/runner/selftest.sh        (from the top; tests/run.sh runs it)
# The scratch build (a temporary directory) holds the unit fixtures of
# tests/runner/unit/ (shell scripts, and check_fixture.c built on the real
# tests/unit/check.h), a stand-in CLI (tests/runner/trainsim), a source
# list with one test that was never built, and two stand-in fuzz targets
# (tests/runner/fuzz/); the golden cases are those of tests/runner/golden/
# (their nested JSON in tests/runner/json/).  tests/run.sh runs there with TS_TIMEOUT=2 (the
# hangs cost 2 s each), and its output must be tests/runner/expected line
# for line, with the closing counts that file gives.  A second tree of
# passing tests alone must pass, and tests/summary.awk (make test's closing
# lines) must add the two runs up.  Each check prints "ok ..." or
# "FAIL runner: ..."; the last line is "runner: N passed, N failed".
R=tests/runner
pass=0
fail=0
check() { # check WHAT CONDITION...
	what=$1
	shift
	if "$@"; then
		pass=$((pass + 1))
		echo "ok $what"
	else
		fail=$((fail + 1))
		echo "FAIL runner: $what"
	fi
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
B=$tmp/build
mkdir -p "$B/tests" "$tmp/src" "$tmp/pass/build/tests" "$tmp/pass/src" "$tmp/pass/golden"

# the tree of every outcome
cp "$R/trainsim" "$B/trainsim"
for f in "$R"/unit/test_*.sh; do
	n=$(basename "$f" .sh)
	cp "$f" "$B/tests/$n"
done
check "tests/runner/unit/check_fixture.c builds on tests/unit/check.h" \
	cc -std=c11 -Itests/unit -o "$B/tests/test_check" "$R/unit/check_fixture.c"
chmod +x "$B/trainsim" "$B"/tests/test_*
mkdir -p "$tmp/fuzz"
for f in "$R"/fuzz/fuzz_*.sh; do
	cp "$f" "$tmp/fuzz/$(basename "$f" .sh)"
done
chmod +x "$tmp"/fuzz/fuzz_*
# a make dependency file: not executable, not a test
echo "test_check: tests/unit/check.h" >"$B/tests/test_check.d"
for f in "$B"/tests/test_*; do
	[ -x "$f" ] && : >"$tmp/src/$(basename "$f").c"
done
: >"$tmp/src/test_unbuilt.c"

t0=$(date +%s)
env -u VALGRIND TS_SELFTEST=0 TS_TIMEOUT=2 TS_JOBS=2 \
	TS_GOLDEN=$R/golden TS_UNIT_SRC="$tmp/src" FUZZ_DIR="$tmp/fuzz" FUZZ_SECONDS=1 \
	sh tests/run.sh "$B" >"$tmp/out" 2>&1
rc=$?
secs=$(($(date +%s) - t0))
sed "s|@BUILD@|$B|g; s|@FUZZ@|$tmp/fuzz|g" "$R/expected" >"$tmp/want"
# the shell's own word on a killed child ("Aborted", "Segmentation fault
# (core dumped)") differs from shell to shell, and a fuzz target's seconds
# from run to run: not compared
grep -Ev '^  .*(Aborted|Segmentation fault)' "$tmp/out" |
	sed 's/ runs in [0-9]* s,/ runs in S s,/' >"$tmp/got"

check "tests/run.sh exits 1 when tests fail (got $rc)" [ "$rc" = 1 ]
# each outcome: its report and its count, then the closing lines
grep -E '^(FAIL|# )' "$tmp/want" >"$tmp/lines"
while IFS= read -r line; do
	check "the output has: $line" grep -Fxq -e "$line" "$tmp/got"
done <"$tmp/lines"
check "the output is tests/runner/expected, line for line" cmp -s "$tmp/got" "$tmp/want"
cmp -s "$tmp/got" "$tmp/want" || diff "$tmp/want" "$tmp/got" | head -n 40 | sed 's/^/  /'
# the hangs sleep 600 s; cut at 2 s, the run takes 5 to 15 s here (the
# hanging unit binary, then the hanging cases, two at a time): 60 s leaves
# room for a loaded machine and none for an uncut hang
check "the hangs were cut at 2 s ($secs s in all, want under 60)" [ "$secs" -lt 60 ]

# the tree of passing tests alone
cp "$R/trainsim" "$tmp/pass/build/trainsim"
cp "$R/unit/test_pass.sh" "$tmp/pass/build/tests/test_pass"
chmod +x "$tmp/pass/build/trainsim" "$tmp/pass/build/tests/test_pass"
: >"$tmp/pass/src/test_pass.c"
cp -R "$R"/golden/pass_* "$tmp/pass/golden/"
env -u VALGRIND -u FUZZ_DIR TS_SELFTEST=0 TS_TIMEOUT=2 TS_JOBS=2 \
	TS_GOLDEN="$tmp/pass/golden" TS_UNIT_SRC="$tmp/pass/src" \
	sh tests/run.sh "$tmp/pass/build" >"$tmp/pass/out" 2>&1
rc=$?
check "tests/run.sh exits 0 when every test passes (got $rc)" [ "$rc" = 0 ]
check "3 checks and 3 cases pass: '$(tail -n 1 "$tmp/pass/out")'" \
	[ "$(tail -n 1 "$tmp/pass/out")" = "6 passed, 0 failed" ]
check "nothing fails there" [ "$(grep -c '^FAIL' "$tmp/pass/out")" = 0 ]

# make test's closing lines (tests/summary.awk): both runs added up, each
# kind apart; 140 + 3 assertions passed, 16 + 0 failed, 3 + 3 cases passed,
# 18 + 0 failed, 1 fuzz target each, 144 + 6 in all and 35 failed; a log
# without its count fails
awk -f tests/summary.awk "$tmp/out" "$tmp/pass/out" >"$tmp/sum"
rc=$?
printf '%s\n' "# make test, plain and under the sanitizers:" \
	"# assertions: 143 passed, 16 failed" "# golden cases: 6 passed, 18 failed" \
	"# fuzz targets: 1 passed, 1 failed" "# runner checks: 0 passed, 0 failed" \
	"150 passed, 35 failed" >"$tmp/sum_want"
check "tests/summary.awk adds both logs up, each kind apart" cmp -s "$tmp/sum" "$tmp/sum_want"
check "tests/summary.awk fails when tests failed (got $rc)" [ "$rc" = 1 ]
sed '$d' "$tmp/pass/out" >"$tmp/pass/cut"
awk -f tests/summary.awk "$tmp/pass/out" "$tmp/pass/cut" >"$tmp/sum"
rc=$?
check "tests/summary.awk fails on a log without its last line (got $rc)" [ "$rc" = 1 ]
check "tests/summary.awk says the logs do not add up" \
	grep -q '^FAIL make test: the logs do not add up' "$tmp/sum"

echo "runner: $pass passed, $fail failed"
[ "$fail" -eq 0 ]

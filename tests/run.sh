#!/bin/sh
# run.sh - run every unit test binary, every golden end-to-end case, the
# fuzz targets (FUZZ_DIR) and the runner's own self-test; end with one line
# "N passed, N failed" that counts every failure.
#   tests/run.sh BUILD_DIR [SANITIZERS]
# Run from the top of the tree.
#
# Unit tests: every executable BUILD_DIR/tests/test_*, one at a time, with
# stdin from /dev/null, under `timeout`.  Each prints "RESULT PASSED FAILED
# NAME" (tests/unit/check.h) and a line "FAIL ..." for each failed check.
# Its failures are the larger of RESULT's FAILED and the number of lines of
# its output (stdout and stderr) that start with "FAIL", plus one when the
# run itself went wrong: no RESULT line, a timeout, a signal (a crash, a
# sanitizer's abort), or a non-zero exit status with no failure reported.
# A source tests/unit/test_X.c (TS_UNIT_SRC) without its binary is one
# failure ("not built"), and so is a build with no unit binaries at all.
#
# A golden case is a directory tests/golden/NAME/ (TS_GOLDEN) with
#   cmd     the arguments after `trainsim` (shell words), run from the top;
#           required: a case without it fails ("no cmd file")
#   status  the expected exit status (default 0)
#   stderr  the expected standard error, exactly (default: empty)
#   stdout  the expected standard output, numbers within rtol 1e-6 (optional)
#   tol     "RTOL ATOL" for the stdout comparison (optional)
#   keys    lines "KEY WANT ATOL  # where WANT comes from": each KEY, a path
#           into the JSON on stdout (read by tests/jsonpath.c: a plain name
#           is a top-level key, sections[1].energy_aux_kwh a nested one,
#           indices from 0), must name a JSON number within ATOL (default
#           0) of WANT (a number), or equal WANT (a string, written with its
#           quotes, or true, false, null); a missing key or index, an
#           output that is not JSON, a null, "nan", false, an object or any
#           other non-number against a numeric WANT fails, and so does a
#           line that is not KEY WANT [ATOL]
#   why     where the expected numbers come from (for the reader; not run)
#   post    a shell script run after the command, from the top, with
#           TS_TMP (the case's scratch directory, also visible to cmd as
#           $TS_TMP), STDOUT (the captured output) and TS_BIN (the binary
#           under test, for the script's own runs, which are not under
#           valgrind); it fails the case by exiting non-zero, its output
#           saying why (tests/options.sh: the options_* cases;
#           tests/outputs.sh: the outputs_* cases)
#   novalgrind  why the cmd runs without valgrind even under VALGRIND=1 (a
#           case of many simulations, tens of seconds under valgrind, whose
#           memory the sanitizer half checks with ASan and LeakSanitizer)
# Any other file in a case's directory fails it (a misspelt name would
# skip its check).  The cmd and the post each run under `timeout`.
#
# Limits (`timeout`, coreutils; a run past its limit is killed and fails,
# its name and "timed out" in the report; TS_TIMEOUT=S sets the unit and
# golden ones to S seconds):
#   300 s  a unit binary (the slowest, test_plot: 12 s plainly, 28 s under
#          ASan/UBSan)
#   120 s  a golden case's cmd, and again its post (the slowest case:
#          options_response 4 s plainly, options_maxload 18 s under
#          ASan/UBSan)
#   300 s  the same under valgrind (the slowest: timetable_flat_eco 16 s;
#          response_run_random, 50 s, runs without it: novalgrind)
#   the fuzz targets: FUZZ_SECONDS + 60 s each; the self-test: 120 s
# (each timed alone, on the shared 2-core machine)
#
# The closing lines count each kind apart, then everything:
#   # assertions: N passed, N failed       (the unit tests' checks)
#   # golden cases: N passed, N failed
#   # fuzz targets: N passed, N failed
#   # runner checks: N passed, N failed    (tests/runner/selftest.sh)
#   N passed, N failed
# Environment:
#   VALGRIND=1   run the golden cases under valgrind (when it is installed and
#                the build has no sanitizer): a memory error or a definite leak
#                fails the case (valgrind's status 99, its report in the log)
#   FUZZ_DIR=D   also run the libFuzzer targets D/fuzz_* (tests/fuzz/run.sh)
#                for FUZZ_SECONDS (default 3) each; each target is one test
#   TS_JOBS=N    golden cases at a time (default: the machine's processors)
#   TS_SELFTEST=0  skip the runner's self-test (the self-test's own run)
#   TS_GOLDEN=D, TS_UNIT_SRC=D   other golden cases and unit sources
#                (the self-test's fixtures)
BUILD=${1:-build}
SAN=${2:-}
BIN=$BUILD/trainsim
GOLDEN=${TS_GOLDEN:-tests/golden}
UNIT_SRC=${TS_UNIT_SRC:-tests/unit}
RUN=""
if [ "${VALGRIND:-0}" = 1 ] && [ -z "$SAN" ]; then
	if command -v valgrind >/dev/null 2>&1; then
		RUN="valgrind"
	else
		echo "# valgrind is not installed: the golden cases run without it"
	fi
fi
UNIT_LIMIT=${TS_TIMEOUT:-300}
if [ -n "$RUN" ]; then
	GOLDEN_LIMIT=${TS_TIMEOUT:-300}
else
	GOLDEN_LIMIT=${TS_TIMEOUT:-120}
fi
# Sanitizer reports abort (status 134), never the 1 of a rejected input.
export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1
export UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cc -O2 -o "$tmp/numdiff" tests/numdiff.c -lm || { echo "0 passed, 1 failed"; exit 1; }
cc -O2 -o "$tmp/jsonpath" tests/jsonpath.c || { echo "0 passed, 1 failed"; exit 1; }

# how a run under `timeout` ended, for the report; empty when it exited
# by itself: ended RC SECONDS LIMIT [NOTE]
ended() {
	if { [ "$1" = 124 ] || [ "$1" = 137 ]; } && [ "$2" -ge "$3" ]; then
		echo "timed out after $3 s${4:-}"
	elif [ "$1" -gt 128 ]; then
		echo "killed by signal $(($1 - 128)) (SIG$(kill -l $(($1 - 128)) 2>/dev/null))"
	fi
}

ap=0
af=0
for src in "$UNIT_SRC"/test_*.c; do
	[ -f "$src" ] || continue
	n=$(basename "$src" .c)
	[ -x "$BUILD/tests/$n" ] && continue
	echo "FAIL unit $n: not built ($BUILD/tests/$n missing: make tests-bin)"
	af=$((af + 1))
done
nbin=0
for t in "$BUILD"/tests/test_*; do
	[ -f "$t" ] && [ -x "$t" ] || continue
	nbin=$((nbin + 1))
	n=$(basename "$t")
	t0=$(date +%s)
	timeout -k 10 "$UNIT_LIMIT" "$t" </dev/null >"$tmp/out" 2>&1
	rc=$?
	secs=$(($(date +%s) - t0))
	res=$(grep -E '^RESULT [0-9]+ [0-9]+( |$)' "$tmp/out" | tail -n 1)
	lines=$(grep -c '^FAIL' "$tmp/out")
	p=0
	f=0
	[ -z "$res" ] || { p=$(echo "$res" | awk '{print $2}'); f=$(echo "$res" | awk '{print $3}'); }
	grep '^FAIL' "$tmp/out"
	if [ "$lines" -gt "$f" ]; then
		[ -z "$res" ] || echo "FAIL $n: more FAIL lines ($lines) than its RESULT's failures ($f): $lines counted"
		f=$lines
	fi
	why=$(ended "$rc" "$secs" "$UNIT_LIMIT" " (TS_TIMEOUT)")
	if [ -z "$why" ] && [ -z "$res" ]; then
		why="no RESULT line (exit status $rc)"
	elif [ -z "$why" ] && [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
		why="exit status $rc without a reported failure"
	fi
	if [ -n "$why" ]; then
		f=$((f + 1))
		grep -v '^FAIL' "$tmp/out" | tail -n 20 | sed 's/^/  /' >"$tmp/tail"
		if [ -s "$tmp/tail" ]; then
			echo "FAIL $n: $why; the end of its output:"
			cat "$tmp/tail"
		else
			echo "FAIL $n: $why; no other output"
		fi
	fi
	ap=$((ap + p))
	af=$((af + f))
	echo "# unit $n: $p passed, $f failed"
done
if [ "$nbin" -eq 0 ]; then
	echo "FAIL unit: no test binaries in $BUILD/tests (make tests-bin)"
	af=$((af + 1))
fi

# The cases run several at a time (TS_JOBS, default: the machine's
# processors), each in a scratch directory of its own; their reports come
# out in the cases' order.
jobs=${TS_JOBS:-$(getconf _NPROCESSORS_ONLN 2>/dev/null || echo 1)}
mkdir -p "$tmp/cases"
for d in "$GOLDEN"/*/; do
	[ -d "$d" ] && printf '%s\n' "$d"
done | xargs -P "$jobs" -I CASE sh -c '
	d=$1; n=$(basename "$d"); mkdir -p "$5/cases/$n"
	TS_GOLDEN_LIMIT=$6 sh tests/golden_case.sh "$2" "$3" "$4" "$5/cases/$n" "$d" "$7" \
		>"$5/cases/$n.report" 2>&1
	echo $? >"$5/cases/$n.rc"' sh CASE "$BIN" "$RUN" "$tmp/numdiff" "$tmp" "$GOLDEN_LIMIT" "$tmp/jsonpath"
gp=0
gf=0
for d in "$GOLDEN"/*/; do
	[ -d "$d" ] || continue
	n=$(basename "$d")
	if [ "$(cat "$tmp/cases/$n.rc" 2>/dev/null)" = 0 ]; then
		gp=$((gp + 1))
	else
		gf=$((gf + 1))
		if [ -s "$tmp/cases/$n.report" ]; then
			cat "$tmp/cases/$n.report"
		else
			echo "FAIL golden $n: did not run"
		fi
	fi
done

fp=0
ff=0
fnote="not run: FUZZ_DIR unset"
if [ -n "${FUZZ_DIR:-}" ]; then
	if ls "$FUZZ_DIR"/fuzz_* >/dev/null 2>&1; then
		fs=${FUZZ_SECONDS:-3}
		# each target's FUZZ_SECONDS and a minute more for its start and end
		flimit=$(($(ls "$FUZZ_DIR"/fuzz_* | wc -l) * (fs + 60)))
		t0=$(date +%s)
		timeout -k 10 "$flimit" sh tests/fuzz/run.sh "$FUZZ_DIR" "$fs" </dev/null >"$tmp/fuzz" 2>&1
		rc=$?
		secs=$(($(date +%s) - t0))
		grep -v '^fuzz: [0-9]* passed' "$tmp/fuzz" | sed 's/^fuzz /# fuzz /; s/^[^#F]/  &/'
		fp=$(sed -n 's/^fuzz: \([0-9]*\) passed, \([0-9]*\) failed.*$/\1/p' "$tmp/fuzz")
		ff=$(sed -n 's/^fuzz: \([0-9]*\) passed, \([0-9]*\) failed.*$/\2/p' "$tmp/fuzz")
		if [ -z "$fp" ]; then
			why=$(ended "$rc" "$secs" "$flimit")
			echo "FAIL fuzz: tests/fuzz/run.sh ended early${why:+: $why}"
			fp=$(grep -c '^fuzz [^ ]*: ok' "$tmp/fuzz")
			ff=$(($(grep -c '^FAIL fuzz' "$tmp/fuzz") + 1))
		fi
		fnote="${fs} s each"
	else
		fnote="no targets in $FUZZ_DIR (clang with libFuzzer not installed?)"
	fi
fi

# The runner's own checks: tests/runner/selftest.sh runs this script on a
# scratch tree of passing, failing, crashing and hanging tests.
rp=0
rf=0
rnote="skipped: TS_SELFTEST=0"
if [ "${TS_SELFTEST:-1}" != 0 ]; then
	rnote="tests/runner/selftest.sh"
	t0=$(date +%s)
	timeout -k 10 120 sh tests/runner/selftest.sh </dev/null >"$tmp/self" 2>&1
	rc=$?
	secs=$(($(date +%s) - t0))
	grep '^FAIL' "$tmp/self"
	rp=$(sed -n 's/^runner: \([0-9]*\) passed, \([0-9]*\) failed$/\1/p' "$tmp/self")
	rf=$(sed -n 's/^runner: \([0-9]*\) passed, \([0-9]*\) failed$/\2/p' "$tmp/self")
	if [ -z "$rp" ] || { [ "$rc" -ne 0 ] && [ "$rf" -eq 0 ]; }; then
		why=$(ended "$rc" "$secs" 120)
		echo "FAIL runner: tests/runner/selftest.sh ended without its count (exit status $rc${why:+, $why})"
		grep -v '^FAIL' "$tmp/self" | tail -n 20 | sed 's/^/  /'
		rp=${rp:-0}
		rf=$((${rf:-0} + 1))
	fi
fi

echo "# assertions: $ap passed, $af failed; unit tests in $BUILD/tests"
echo "# golden cases: $gp passed, $gf failed; ${RUN:+under valgrind, }in $GOLDEN"
echo "# fuzz targets: $fp passed, $ff failed; $fnote"
echo "# runner checks: $rp passed, $rf failed; $rnote"
pass=$((ap + gp + fp + rp))
fail=$((af + gf + ff + rf))
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]

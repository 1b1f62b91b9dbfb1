#!/bin/sh
# golden_case.sh - one golden end-to-end case (see tests/run.sh for the
# files a case holds and the rules), run by tests/run.sh, several at a time.
#   tests/golden_case.sh BIN RUN NUMDIFF SCRATCH CASE_DIR [JSONPATH]
# RUN is "valgrind" or empty; SCRATCH a fresh directory of the case's own;
# NUMDIFF and JSONPATH the builds of tests/numdiff.c and tests/jsonpath.c
# (without JSONPATH, a case with keys builds its own in SCRATCH);
# TS_GOLDEN_LIMIT the seconds the cmd, and then the post, may take (120).
# Prints nothing and exits 0 when the case passes; prints what failed and
# exits 1 otherwise.
BIN=$1
RUN=$2
NUMDIFF=$3
tmp=$4
d=${5%/}
JSONPATH=${6:-}
LIMIT=${TS_GOLDEN_LIMIT:-120}
name=$(basename "$d")
fail() {
	echo "FAIL golden $name: $1"
	exit 1
}
[ -f "$d/cmd" ] || fail "no cmd file"
for f in "$d"/*; do
	case ${f##*/} in
	cmd | status | stderr | stdout | tol | keys | why | post | novalgrind) ;;
	*) fail "unknown file ${f##*/} (cmd status stderr stdout tol keys why post novalgrind)" ;;
	esac
done
want_status=0
[ -f "$d/status" ] && want_status=$(cat "$d/status")
case $want_status in
'' | *[!0-9]*) fail "status file holds '$want_status', not an exit status" ;;
esac
mkdir -p "$tmp/work"
TS_TMP="$tmp/work"
eval "set -- $(cat "$d/cmd")"
t0=$(date +%s)
# a case of many simulations may run without valgrind (its file says why);
# the sanitizer half checks its memory
[ -f "$d/novalgrind" ] && [ -s "$d/novalgrind" ] && RUN=""
if [ -n "$RUN" ]; then
	timeout -k 10 "$LIMIT" valgrind -q --error-exitcode=99 --leak-check=full \
		--errors-for-leak-kinds=definite --show-leak-kinds=definite \
		--log-file="$tmp/valgrind" "$BIN" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
else
	timeout -k 10 "$LIMIT" "$BIN" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
fi
rc=$?
secs=$(($(date +%s) - t0))
ok=1
why=""
if { [ "$rc" = 124 ] || [ "$rc" = 137 ]; } && [ "$secs" -ge "$LIMIT" ]; then
	ok=0
	why="cmd timed out after $LIMIT s (TS_TIMEOUT)"
elif [ -n "$RUN" ] && [ "$rc" = 99 ]; then
	ok=0
	why="valgrind: $(grep -m 3 -E '== [A-Z]' "$tmp/valgrind" | tr '\n' ' ')"
elif [ "$rc" != "$want_status" ]; then
	ok=0
	why="exit status $rc, want $want_status"
elif [ -f "$d/stderr" ]; then
	cmp -s "$tmp/stderr" "$d/stderr" || { ok=0; why="stderr differs"; }
elif [ -s "$tmp/stderr" ]; then
	ok=0
	why="unexpected stderr"
fi
if [ $ok = 1 ] && [ -f "$d/stdout" ]; then
	tol="1e-6 1e-9"
	[ -f "$d/tol" ] && tol=$(cat "$d/tol")
	# shellcheck disable=SC2086
	"$NUMDIFF" "$tmp/stdout" "$d/stdout" $tol 2>"$tmp/nd" || { ok=0; why=$(cat "$tmp/nd"); }
fi
if [ $ok = 1 ] && [ -f "$d/keys" ]; then
	# the output's JSON flattened by tests/jsonpath.c, one value a line
	# ("V PATH TEXT", "O PATH N", "A PATH N"), then each line of keys
	# against it, its KEY a path (sections[1].energy_aux_kwh; a plain name
	# is the top-level key)
	if [ -z "$JSONPATH" ]; then
		JSONPATH=$tmp/jsonpath
		cc -O2 -o "$JSONPATH" tests/jsonpath.c 2>"$tmp/jp" || fail "tests/jsonpath.c does not build: $(head -n 3 "$tmp/jp")"
	fi
	if ! "$JSONPATH" "$tmp/stdout" >"$tmp/flat" 2>"$tmp/jp"; then
		ok=0
		why="keys: the output is not JSON: $(head -n 1 "$tmp/jp")"
	fi
fi
if [ $ok = 1 ] && [ -f "$d/keys" ]; then
	msg=$(awk '
	FILENAME == ARGV[1] {
		t1 = index($0, "\t")
		rest = substr($0, t1 + 1)
		t2 = index(rest, "\t")
		p = substr(rest, 1, t2 - 1)
		if (!(p in kind)) {
			kind[p] = substr($0, 1, t1 - 1)
			got[p] = substr(rest, t2 + 1)
		}
		next
	}
	{ sub(/#.*/, "") }
	NF == 0 { next }
	{
		key = $1
		rest = $0
		sub(/^[ \t]*[^ \t]+[ \t]*/, "", rest)
		sub(/[ \t]+$/, "", rest)
		if (rest ~ /^"/) {
			want = rest
			atol = ""
		} else if (NF == 2 || NF == 3) {
			want = $2
			atol = NF == 3 ? $3 : "0"
		} else {
			print "keys: \047" key " " rest "\047 is not KEY WANT [ATOL]"
			next
		}
		wants = want (atol == "" ? "" : " +- " atol)
		if (!(key in kind)) {
			# an index past the end of its array says so
			why = ""
			for (j = 1; j <= length(key); j++) {
				if (substr(key, j, 1) != "[")
					continue
				a = substr(key, 1, j - 1)
				ix = substr(key, j + 1)
				sub(/[^0-9].*/, "", ix)
				if (a in kind && kind[a] == "A" && ix != "" && ix + 0 >= got[a] + 0) {
					why = ": " a " has " got[a] " elements"
					break
				}
			}
			print key " is missing" why ", want " wants
			next
		}
		g = got[key]
		if (kind[key] == "O")
			g = "an object of " g " members"
		else if (kind[key] == "A")
			g = "an array of " g " elements"
		if (want ~ /^"/ || want == "true" || want == "false" || want == "null") {
			if (g != want)
				print key " is " g ", want " want
			next
		}
		# WANT and ATOL as a keys file may write them; the value as JSON does
		num = "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$"
		if (want !~ num || atol !~ num) {
			print "keys: \047" key " " rest "\047: WANT and ATOL must be numbers"
			next
		}
		if (kind[key] != "V" || g !~ /^-?(0|[1-9][0-9]*)([.][0-9]+)?([eE][-+]?[0-9]+)?$/) {
			print key " is " g ", not a number, want " wants
			next
		}
		dv = (g + 0) - (want + 0)
		if (dv > atol + 0 || -dv > atol + 0)
			print key " is " g ", want " wants
	}' "$tmp/flat" "$d/keys")
	[ -z "$msg" ] || { ok=0; why=$msg; }
fi
if [ $ok = 1 ] && [ -f "$d/post" ]; then
	t0=$(date +%s)
	# into a file, not a pipe: a child the script leaves behind holds no
	# pipe open, so nothing here waits past the limit
	TS_TMP="$tmp/work" STDOUT="$tmp/stdout" TS_BIN="$BIN" \
		timeout -k 10 "$LIMIT" sh "$d/post" </dev/null >"$tmp/post" 2>&1
	rc=$?
	msg=$(cat "$tmp/post")
	secs=$(($(date +%s) - t0))
	if { [ "$rc" = 124 ] || [ "$rc" = 137 ]; } && [ "$secs" -ge "$LIMIT" ]; then
		ok=0
		why="post timed out after $LIMIT s (TS_TIMEOUT)${msg:+: $msg}"
	elif [ "$rc" != 0 ]; then
		ok=0
		why="post: $msg"
	fi
fi
if [ $ok = 1 ]; then
	exit 0
fi
echo "FAIL golden $name: $why"
echo "  cmd: trainsim $(cat "$d/cmd")"
sed 's/^/  stderr: /' "$tmp/stderr" | head -n 5
exit 1

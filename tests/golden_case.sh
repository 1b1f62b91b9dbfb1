#!/bin/sh
# golden_case.sh - one golden end-to-end case (see tests/run.sh for the
# files a case holds and the rules), run by tests/run.sh, several at a time.
#   tests/golden_case.sh BIN RUN NUMDIFF SCRATCH CASE_DIR
# RUN is "valgrind" or empty; SCRATCH a fresh directory of the case's own;
# TS_GOLDEN_LIMIT the seconds the cmd, and then the post, may take (120).
# Prints nothing and exits 0 when the case passes; prints what failed and
# exits 1 otherwise.
BIN=$1
RUN=$2
NUMDIFF=$3
tmp=$4
d=${5%/}
LIMIT=${TS_GOLDEN_LIMIT:-120}
name=$(basename "$d")
fail() {
	echo "FAIL golden $name: $1"
	exit 1
}
[ -f "$d/cmd" ] || fail "no cmd file"
for f in "$d"/*; do
	case ${f##*/} in
	cmd | status | stderr | stdout | tol | keys | why | post) ;;
	*) fail "unknown file ${f##*/} (cmd status stderr stdout tol keys why post)" ;;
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
if [ -n "$RUN" ]; then
	timeout -k 10 "$LIMIT" valgrind -q --error-exitcode=99 --leak-check=full \
		--errors-for-leak-kinds=definite --show-leak-kinds=definite \
		--log-file="$tmp/valgrind" "$BIN" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
else
	timeout -k 10 "$LIMIT" "$BIN" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
fi
rc=$?
secs=$(($(date +%s) - t0))
# a number as JSON writes it, and one as a keys file may
json_num='^-?(0|[1-9][0-9]*)([.][0-9]+)?([eE][-+]?[0-9]+)?$'
want_num='^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$'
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
	msg=$(sed 's/#.*//' "$d/keys" | while read -r key rest; do
		[ -n "$key" ] || continue
		case "$rest" in
		\"*) want=$(printf '%s' "$rest" | sed 's/[[:space:]]*$//'); atol= ;;
		*)
			# shellcheck disable=SC2086
			set -- $rest
			want=${1:-}; atol=${2:-}
			if [ $# -gt 2 ] || [ -z "$want" ]; then
				echo "keys: '$key $rest' is not KEY WANT [ATOL]"
				continue
			fi
			;;
		esac
		got=$(sed -n "s/^ *\"$key\": \(.*[^,]\),\{0,1\}\$/\1/p" "$tmp/stdout" | head -n 1)
		if ! grep -q "^ *\"$key\": " "$tmp/stdout"; then
			echo "$key is missing, want $want${atol:+ +- $atol}"
			continue
		fi
		case "$want" in
		\"*|true|false|null) [ "$got" = "$want" ] || echo "$key is $got, want $want" ;;
		*)
			if ! printf '%s\n' "$want" | grep -Eq "$want_num" ||
				! printf '%s\n' "${atol:-0}" | grep -Eq "$want_num"; then
				echo "keys: '$key $rest': WANT and ATOL must be numbers"
			elif ! printf '%s\n' "$got" | grep -Eq "$json_num"; then
				echo "$key is $got, not a number, want $want +- ${atol:-0}"
			else
				awk -v g="$got" -v w="$want" -v t="${atol:-0}" \
					'BEGIN { d = g - w; if (d > t + 0 || -d > t + 0) exit 1 }' ||
					echo "$key is $got, want $want +- ${atol:-0}"
			fi
			;;
		esac
	done)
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

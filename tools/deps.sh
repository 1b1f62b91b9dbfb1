#!/bin/sh
# deps.sh - install the Debian packages named on the command line when any
# is missing; non-interactive, as root (or through sudo when not root).
#   sh tools/deps.sh PACKAGE...   (make deps, make test-deps)
missing=""
for p in "$@"; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
		missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "deps: installing$missing"
if [ "$(id -u)" -eq 0 ]; then SUDO=""; elif command -v sudo >/dev/null; then SUDO="sudo -n"; else
	echo "deps: missing packages:$missing; run 'make deps' (or 'make test-deps') as root" >&2
	exit 1
fi
# through env: sudo does not pass the caller's environment on
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq || exit 1
# shellcheck disable=SC2086
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing || exit 1

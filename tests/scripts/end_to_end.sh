# What the end-to-end scripts share (sourced, after `set -u`, as `source "$(dirname "$0")/end_to_end.sh" NAME "$@"`):
# $rendu, the binary given as the first argument, made absolute; a scratch folder, removed on exit, as the working
# folder; fail, lines and png_size; and finish, which reports and sets the exit status.
[ $# -ge 2 ] || { echo "FAIL: usage: $1.sh PATH_TO_RENDU" >&2; exit 1; }
e2e_name=$1
rendu=$2
[ -x "$rendu" ] || { echo "FAIL: $rendu is not an executable" >&2; exit 1; }
rendu=$(cd "$(dirname "$rendu")" && pwd)/$(basename "$rendu")  # the checks run in a scratch folder
work=$(mktemp -d "${TMPDIR:-/tmp}/rendu_$e2e_name.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
lines() { if [ -s "$1" ]; then wc -l <"$1" | tr -d ' '; else echo 0; fi; }

# Width and height from a PNG's IHDR chunk, after checking the 8-byte signature: "W H", or nothing if not a PNG.
png_size() {
  [ "$(od -An -tx1 -N8 "$1" | tr -d ' \n')" = "89504e470d0a1a0a" ] || return 1
  echo "$(od -An -tu4 --endian=big -j16 -N4 "$1" | tr -d ' ') $(od -An -tu4 --endian=big -j20 -N4 "$1" | tr -d ' ')"
}

finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures check(s) failed" >&2
    exit 1
  fi
  echo "$e2e_name: all checks passed"
}

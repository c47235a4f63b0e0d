# Sourced by the end-to-end scripts: a temporary folder removed on exit, and check NAME
# EXPECTED ACTUAL, which prints ok or a diff and counts failures; `finish` sets the exit status.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
check() {  # name, expected, actual
  if [ "$2" != "$3" ]; then
    echo "FAIL: $1"
    diff <(printf '%s\n' "$2") <(printf '%s\n' "$3") | head -40
    fails=$((fails + 1))
  else
    echo "ok: $1"
  fi
}
finish() {
  [ "$fails" -eq 0 ] || { echo "$fails check(s) failed"; exit 1; }
}

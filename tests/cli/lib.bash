# Shared by the CLI tests: a scratch folder, and checks that print what they saw when they fail.
set -u
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect_exit CODE PATTERN OUTFILE -- command...: the command exits with CODE, its stderr+stdout
# contains PATTERN (grep -E), and OUTFILE (if not "-") does not exist afterwards.
expect_exit() {
    local code=$1 pattern=$2 outfile=$3
    shift 4
    local log="$WORK/log.txt"
    "$@" >"$log" 2>&1
    local got=$?
    [ "$got" -eq "$code" ] || fail "'$*' exited $got, expected $code: $(cat "$log")"
    grep -qE -- "$pattern" "$log" || fail "'$*' output lacks /$pattern/: $(cat "$log")"
    if [ "$outfile" != "-" ] && [ -e "$outfile" ]; then fail "'$*' left $outfile behind"; fi
    if [ "$outfile" != "-" ] && ls "$(dirname "$outfile")" | grep -q '\.tmp'; then fail "'$*' left a temporary file"; fi
}

finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    echo "all checks passed"
    exit 0
}

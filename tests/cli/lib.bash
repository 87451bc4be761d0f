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

# image_matches A B [LEVELS] [PERCENT]: OpenImageIO's idiff finds at most PERCENT% of the pixels
# (default 0.1, filament's tolerance) off by more than LEVELS/255 (default 5) in some channel of
# R, G, B (alpha is left out). The images are 8-bit, so the threshold sits half a level above
# LEVELS; -warn matches -fail so that exit 0 means within tolerance and anything else does not.
image_matches() {
    local a=$1 b=$2 levels=${3:-5} percent=${4:-0.1} t
    t=$(python3 -c "import sys; print((float(sys.argv[1]) + 0.5) / 255)" "$levels")
    oiiotool "$a" --ch R,G,B -o "$WORK/idiff-a.png" || return 4
    oiiotool "$b" --ch R,G,B -o "$WORK/idiff-b.png" || return 4
    echo "idiff: $a against $b (off: more than $levels/255; allowed: $percent%)"
    idiff -fail "$t" -failpercent "$percent" -warn "$t" -warnpercent "$percent" "$WORK/idiff-a.png" "$WORK/idiff-b.png"
}

# not_blank IMAGE: IMAGE is not one flat colour (tests/cli/not_blank.py says what that means).
CLI_TESTS_DIR=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
not_blank() {
    python3 "$CLI_TESTS_DIR/not_blank.py" "$1"
}

finish() {
    if [ "$failures" -ne 0 ]; then
        echo "$failures check(s) failed"
        exit 1
    fi
    echo "all checks passed"
    exit 0
}

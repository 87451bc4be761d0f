# Sourced by the scripts the window tests run under Xvfb (not a test itself: tests are *.sh).
# demo_window: prints the X window id of the demo ("medusa") once it is mapped, waiting up to
# 30 s; prints nothing when it never appears.
demo_window() {
    local window=""
    for _ in $(seq 1 300); do
        window=$(xdotool search --name '^medusa$' 2>/dev/null | head -1)
        [ -n "$window" ] && break
        sleep 0.1
    done
    echo "$window"
}

# Usage errors exit 2 and say what was wrong; --help works for every command.
. "$(dirname "$0")/lib.bash"
expect_exit 0 "render" - -- "$MEDUSA" --help
for command in render demo bench; do
    expect_exit 0 "--scene" - -- "$MEDUSA" "$command" --help
done
# --version: the version and the git revision the binary was built from.
expect_exit 0 "^medusa [0-9]+\.[0-9]+\.[0-9]+ \(([0-9a-f]{7,}(-dirty)?|unknown.*)\)$" - -- "$MEDUSA" --version
expect_exit 2 "frobnicate" - -- "$MEDUSA" render --frobnicate
expect_exit 2 "width" - -- "$MEDUSA" render --width abc
expect_exit 2 "width" - -- "$MEDUSA" render --width 3
expect_exit 2 "detail-scale" - -- "$MEDUSA" render --detail-scale 1.5
expect_exit 2 "detail-scale" - -- "$MEDUSA" bench --detail-scale fast
expect_exit 2 "frames-in-flight" - -- "$MEDUSA" demo --frames-in-flight 3
expect_exit 2 "frames-in-flight" - -- "$MEDUSA" demo --frames-in-flight 0
expect_exit 2 "out" "$WORK/x.jpg" -- "$MEDUSA" render --out "$WORK/x.jpg"
expect_exit 2 "subcommand|required" - -- "$MEDUSA"
expect_exit 2 "subcommand|teleport" - -- "$MEDUSA" teleport
expect_exit 1 "shot.*nosuchshot" - -- "$MEDUSA" render --shot nosuchshot --out "$WORK/y.png"
finish

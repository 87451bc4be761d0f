# The tree's layering: engine/ knows no technique (no include of passes/ or app/), passes/ knows
# no entry point, OpenImageIO is used only by the image codec module, and no source cites a file
# outside the repository.
. "$(dirname "$0")/lib.bash"
cd "$MEDUSA_SOURCE"
bad=$(grep -rn '#include "passes/\|#include "app/' engine || true)
[ -z "$bad" ] || fail "engine/ includes a technique or the app: $bad"
bad=$(grep -rn '#include "app/' passes || true)
[ -z "$bad" ] || fail "passes/ includes the app: $bad"
# OpenImageIO only in the codec module, so that the program starts without its libraries.
bad=$(grep -rln '#include <OpenImageIO' engine passes app | grep -v '^engine/codec/' || true)
[ -z "$bad" ] || fail "OpenImageIO included outside engine/codec/: $bad"
outside='/w[o]rk/|shared/d[o]cs|shared/s[e]ed'  # bracketed so that this line does not match itself
bad=$(grep -rnE "$outside" engine passes app glsl tests docs scenes README.md || true)
[ -z "$bad" ] || fail "a reference to a file outside the repository: $bad"
finish

# Writes OUT (medusa_revision.h) with the project VERSION and the source tree's git revision,
# only when they changed. Run on every build, so that `medusa --version` names the revision the
# binary was built from (a configure-time value would go stale).
execute_process(COMMAND git -C "${SOURCE}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR revision STREQUAL "")
  set(revision "unknown (not built from a git checkout)")
endif()
set(text "#pragma once\n#define MEDUSA_VERSION \"${VERSION}\"\n#define MEDUSA_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()

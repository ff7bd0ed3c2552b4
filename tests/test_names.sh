#!/usr/bin/env bash
# ctest discovers one test per Catch2 test case by name and splits a name at ';' into two tests
# that match no case, so such a case would never run: no test case may have ';' in its name.
set -euo pipefail
if grep -rnE --include='*.cpp' 'TEST_CASE\("[^"]*;' "$1"; then
  echo "a test case name above holds ';': ctest would not run it"
  exit 1
fi

#!/usr/bin/env bash
# The test clang_format: every tracked C++ source is laid out as .clang-format says
# (clang-format 14, Debian 12's). Reformat with:
#   git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$1"
# The layout is clang-format 14's; another version lays some lines out differently, so it
# cannot judge them. Without REQUIRE (set by scripts/test.sh, whose bootstrap installs 14) the
# check is skipped there.
version=$(clang-format --version 2> /dev/null | sed -n 's/.*version \([0-9]*\)\..*/\1/p')
if [ "$version" != "14" ]; then
  if [ -n "${SUMONAV_REQUIRE_CLANG_FORMAT:-}" ]; then
    echo "clang-format 14 is required (found: ${version:-none}; scripts/bootstrap.sh installs it)"
    exit 1
  fi
  echo "sumonav-skip: clang-format 14 not found (found: ${version:-none})"
  exit 77
fi
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2> /dev/null || find . -path ./build -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print)
if [ ${#files[@]} -eq 0 ]; then
  echo "no C++ sources found under $1"
  exit 1
fi
clang-format --dry-run --Werror "${files[@]}"
echo "${#files[@]} files formatted as .clang-format says"

#!/usr/bin/env bash
# Fails when a C++ source differs from .clang-format's style.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
mapfile -t files < <(git ls-files '*.cpp' '*.h' 2>/dev/null || find src tests bench -name '*.cpp' -o -name '*.h')
((${#files[@]})) || exit 0
clang-format --dry-run -Werror "${files[@]}"
echo "format check: ${#files[@]} files clean"

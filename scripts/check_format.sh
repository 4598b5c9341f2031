#!/usr/bin/env bash
# Lists the tracked C/C++ files that clang-format (with the committed .clang-format) would
# change, and exits 1 if there are any. Fix them with:  scripts/check_format.sh --fix
#   scripts/check_format.sh [--fix] [--diff] [--clang-format BIN] [--exclude FILE] [DIR]
#     DIR        the source tree (default: this script's checkout)
#     --diff     also print what would change
#     --fix      reformat the listed files in place (clang-format -i) instead of failing, and
#                regenerate docs/API.md when include/rvk/rvk.h was among them
#     --exclude  a file of paths (relative to DIR, one a line, # comments) not to check: for
#                testing the script only; the tree itself is meant to be clean
# The style is tuned for clang-format 14 (Debian 12); other major versions format some
# constructs differently, so with another version (or none) the check is skipped: exit 77,
# which ctest reports as "Skipped". RVK_FORMAT_ANY_VERSION=1 runs it with any version.
set -euo pipefail
fix=0 diff=0 cf=${CLANG_FORMAT:-} exclude='' dir=''
while [ $# -gt 0 ]; do
  case "$1" in
    --fix) fix=1; shift ;;
    --diff) diff=1; shift ;;
    --clang-format) cf=$2; shift 2 ;;
    --exclude) exclude=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    -*) echo "check_format: unknown option $1" >&2; exit 2 ;;
    *) dir=$1; shift ;;
  esac
done
dir=${dir:-$(dirname "$0")/..}
cd "$dir"
if [ -z "$cf" ]; then
  cf=$(command -v clang-format-14 || command -v clang-format || true)
fi
if [ -z "$cf" ] || ! command -v "$cf" >/dev/null; then
  echo "check_format: SKIPPED: clang-format not found (Debian: apt-get install clang-format)"
  exit 77
fi
version=$("$cf" --version | sed -n 's/.*version \([0-9][0-9]*\)\..*/\1/p' | head -1)
if [ "$version" != 14 ] && [ "${RVK_FORMAT_ANY_VERSION:-0}" != 1 ]; then
  echo "check_format: SKIPPED: $cf is version ${version:-unknown}, the style is tuned for 14" \
       "(RVK_FORMAT_ANY_VERSION=1 checks anyway)"
  exit 77
fi
[ -f .clang-format ] || { echo "check_format: no .clang-format in $PWD" >&2; exit 2; }

patterns=('*.c' '*.cc' '*.cpp' '*.cxx' '*.h' '*.hh' '*.hpp' '*.inc')
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- "${patterns[@]}")
else  # an exported tarball: every such file outside build folders
  mapfile -t files < <(find . \( -path './build*' -o -path './.git' \) -prune -o -type f \
    \( -name '*.c' -o -name '*.cc' -o -name '*.cpp' -o -name '*.cxx' -o -name '*.h' -o -name '*.hh' \
       -o -name '*.hpp' -o -name '*.inc' \) -print | sed 's|^\./||' | sort)
fi
declare -A skip=()
if [ -n "$exclude" ]; then
  while IFS= read -r line; do
    line=${line%%#*}; line=${line%"${line##*[![:space:]]}"}
    [ -n "$line" ] && skip[$line]=1
  done < "$exclude"
fi

bad=()
checked=0
for f in "${files[@]}"; do
  [ -f "$f" ] || continue  # deleted in the work tree
  [ -z "${skip[$f]:-}" ] || continue
  checked=$((checked + 1))
  if ! "$cf" --style=file "$f" | cmp -s - "$f"; then
    bad+=("$f")
    if [ "$diff" = 1 ]; then "$cf" --style=file "$f" | diff -u --label "$f" --label "$f (formatted)" "$f" - || true; fi
  fi
done
if [ ${#bad[@]} -eq 0 ]; then
  echo "check_format: $checked files formatted ($cf, version $version)"
  exit 0
fi
if [ "$fix" = 1 ]; then
  "$cf" --style=file -i "${bad[@]}"
  printf 'reformatted %s\n' "${bad[@]}"
  # docs/API.md quotes rvk.h's declarations: keep it current (ctest api_docs_current).
  if [[ " ${bad[*]} " == *" include/rvk/rvk.h "* ]] && [ -f scripts/gen_api_docs.py ]; then
    python3 scripts/gen_api_docs.py --header include/rvk/rvk.h --output docs/API.md
    echo "regenerated docs/API.md (rvk.h changed)"
  fi
  exit 0
fi
printf '%s\n' "${bad[@]}"
echo "check_format: ${#bad[@]} of $checked files not formatted: scripts/check_format.sh --fix (or --diff to see)"
exit 1

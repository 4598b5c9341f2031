#!/usr/bin/env bash
# The README's C example compiles as it stands, as C99 and as C++17, under
# -Wall -Wextra -Werror -pedantic (a user's -Werror build); and no documentation, example or
# header comment teaches the `= {sizeof p}` initializer, which trips -Wmissing-field-initializers.
# usage: tests/readme_examples.sh <source-dir> <build-dir> [cc] [c++]
set -euo pipefail
src=$(cd "$1" && pwd); build=$(cd "$2" && pwd); cc=${3:-cc}; cxx=${4:-c++}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
# the fenced block after the marker comment
awk '/^<!-- tests\/readme_examples.sh compiles the next block/ {m=1; next}
     m==1 && /^```/ {m=2; next}  m==2 && /^```/ {exit}  m==2 {print}' "$src/README.md" > "$tmp/example.c"
[ -s "$tmp/example.c" ] || { echo "FAIL: README has no marked C example"; exit 1; }
inc=(-I"$src/include" -I"$build/include")
"$cc" -std=c99 -Wall -Wextra -Werror -pedantic "${inc[@]}" -c "$tmp/example.c" -o "$tmp/c.o"
"$cxx" -std=c++17 -Wall -Wextra -Werror -pedantic "${inc[@]}" -x c++ -c "$tmp/example.c" -o "$tmp/cxx.o"
if grep -rnE '[A-Za-z0-9_][[:space:]]*=[[:space:]]*\{[[:space:]]*sizeof' "$src/README.md" "$src/docs" "$src/examples" "$src/include" \
     "$src/bindings/python/README.md"; then
  echo "FAIL: the '= {sizeof x}' idiom above warns under -Wextra; use 'x.struct_size = sizeof x;' + the filler"
  exit 1
fi
echo "README C example: ok"

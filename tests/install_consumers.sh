#!/usr/bin/env bash
# Installs rvk from a build tree into a temporary prefix, then builds and runs the consumers:
# the README's pkg-config lines verbatim, C99 via pkg-config, C++ via find_package (shared and
# static), C-only CMake with the static library, and add_subdirectory embedding, all -Werror.
# Also checks that nothing installed mentions the build or source directory (relocatable).
# usage: tests/install_consumers.sh <build-dir> <source-dir>
set -euo pipefail
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
# Relocatable: move the prefix after installing, and use it from the new place.
mv "$tmp/prefix" "$tmp/moved"; prefix="$tmp/moved"
if grep -rIl -e "$build" -e "$src" "$prefix" >/dev/null 2>&1; then
  echo "installed files mention the build or source tree:"; grep -rIl -e "$build" -e "$src" "$prefix"; exit 1
fi
libdir=$(ls -d "$prefix"/lib*/ | head -1)
test -L "$libdir/librvk.so" && ls "$libdir"/librvk.so.* >/dev/null && test -f "$libdir/librvk.a"
soname=$(objdump -p "$libdir/librvk.so" | awk '/SONAME/ {print $2}')
echo "soname: $soname"
[[ "$soname" == librvk.so.* ]]
# The README's pkg-config lines, run verbatim (with /opt/rvk replaced by the prefix) in a clean
# environment: PKG_CONFIG_PATH as the README sets it, no LD_LIBRARY_PATH, app.c = the C consumer.
awk '/^<!-- tests\/install_consumers.sh runs the next block verbatim/ {m=1; next}
     m==1 && /^```/ {m=2; next}  m==2 && /^```/ {exit}  m==2 {print}' "$src/README.md" \
  | sed "s|/opt/rvk|$prefix|g" > "$tmp/readme_pkgconfig.sh"
grep -q pkg-config "$tmp/readme_pkgconfig.sh" || { echo "FAIL: README has no marked pkg-config block"; exit 1; }
mkdir "$tmp/readme"; cp "$src/examples/c_consumer/main.c" "$tmp/readme/app.c"
echo "README pkg-config lines:"; cat "$tmp/readme_pkgconfig.sh"
(cd "$tmp/readme" && env -u LD_LIBRARY_PATH -u PKG_CONFIG_PATH -u LIBRARY_PATH bash -euo pipefail "$tmp/readme_pkgconfig.sh")
# The C consumer with pkg-config as a strict C99 build.
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_consumer/main.c" $(pkg-config --cflags --libs rvk) \
   -Wl,-rpath,"$libdir" -o "$tmp/c_consumer"
"$tmp/c_consumer"
# Every CMake consumer as a user's -Werror build.
werror=(-DCMAKE_C_FLAGS="-Wall -Wextra -Werror" -DCMAKE_CXX_FLAGS="-Wall -Wextra -Werror" -DCMAKE_BUILD_TYPE=Release)
cmake -S "$src/examples/cpp_consumer" -B "$tmp/cpp" -DCMAKE_PREFIX_PATH="$prefix" "${werror[@]}" >/dev/null
cmake --build "$tmp/cpp" -j2 >/dev/null
"$tmp/cpp/cpp_consumer"
"$tmp/cpp/cpp_consumer_static"
# A C-only project (project(app C)) linking the static library.
cmake -S "$src/examples/c_static_consumer" -B "$tmp/cstatic" -DCMAKE_PREFIX_PATH="$prefix" "${werror[@]}" >/dev/null
cmake --build "$tmp/cstatic" -j2
"$tmp/cstatic/c_static_consumer"
cmake -S "$src/examples/subdirectory" -B "$tmp/sub" -DRVK_SOURCE_DIR="$src" "${werror[@]}" >/dev/null
cmake --build "$tmp/sub" -j2 >/dev/null
"$tmp/sub/subdirectory_consumer"
echo "install + consumers: ok"

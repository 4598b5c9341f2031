#!/usr/bin/env bash
# Installs rvk from a build tree into a temporary prefix, then builds and runs the consumers:
# C99 via pkg-config, C++ via find_package (shared and static), and add_subdirectory embedding.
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
export PKG_CONFIG_PATH="$libdir/pkgconfig"
cc -std=c99 -Wall -Wextra -Werror -pedantic "$src/examples/c_consumer/main.c" $(pkg-config --cflags --libs rvk) \
   -Wl,-rpath,"$libdir" -o "$tmp/c_consumer"
"$tmp/c_consumer"
cmake -S "$src/examples/cpp_consumer" -B "$tmp/cpp" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/cpp" -j2 >/dev/null
"$tmp/cpp/cpp_consumer"
"$tmp/cpp/cpp_consumer_static"
cmake -S "$src/examples/subdirectory" -B "$tmp/sub" -DRVK_SOURCE_DIR="$src" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/sub" -j2 >/dev/null
"$tmp/sub/subdirectory_consumer"
echo "install + consumers: ok"

#!/usr/bin/env bash
# scripts/deps.sh must wait (bounded) for another apt/dpkg process holding the dpkg lock
# instead of failing at once: every apt-get call it makes carries -o DPkg::Lock::Timeout=N.
# Runs deps.sh with stand-ins for apt-get, dpkg-query, dpkg and id on PATH that record the
# calls (nothing is installed); the fake apt-get fails, like the real one, when called without
# the timeout while "another process holds the lock".
# usage: tests/deps_lock_test.sh <source-dir>
set -euo pipefail
src=$(cd "$1" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin"
cat > "$tmp/bin/apt-get" <<'SH'
#!/bin/sh
echo "apt-get $*" >> "$RVK_FAKE_LOG"
case " $* " in
  *" DPkg::Lock::Timeout="[1-9]*) exit 0 ;;
  *) echo "E: Could not get lock /var/lib/dpkg/lock-frontend. It is held by process 4242 (apt-get)" >&2; exit 100 ;;
esac
SH
printf '#!/bin/sh\nexit 1\n' > "$tmp/bin/dpkg-query"   # every package missing
printf '#!/bin/sh\necho arm64\n' > "$tmp/bin/dpkg"
printf '#!/bin/sh\necho 0\n' > "$tmp/bin/id"           # as root: no sudo
chmod +x "$tmp/bin"/*
for stage in demo test aarch64; do
  : > "$tmp/log"
  if ! RVK_FAKE_LOG="$tmp/log" PATH="$tmp/bin:$PATH" bash "$src/scripts/deps.sh" "$stage" > "$tmp/out" 2>&1; then
    cat "$tmp/out" "$tmp/log"; echo "FAIL: deps.sh $stage fails while another process holds the dpkg lock"; exit 1
  fi
  grep -q "apt-get.* install " "$tmp/log" || { cat "$tmp/log"; echo "FAIL: deps.sh $stage did not install"; exit 1; }
done
echo "deps.sh waits for the dpkg lock: ok"

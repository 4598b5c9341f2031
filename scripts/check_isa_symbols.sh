#!/usr/bin/env bash
# One Definition Rule guard for the ISA objects of librvk.
#
# An inline function, a template instantiation (std::vector<T>::_M_realloc_insert, ...) or an
# inline variable is emitted as a weak symbol in a COMDAT group in every object that uses it, and
# the linker keeps ONE copy. If kernels/avx2/x.cc.o and a baseline object (api/, common/, ...)
# both define it, the copy that survives may be the one compiled with -mavx2: the baseline caller
# then runs AVX2 code, which crashes a NAO (SSSE3 Atom). So: no mergeable symbol may be defined
# both in an ISA object (kernels/{ssse3,avx2,avx512,neon}/) and in a baseline object or another
# ISA's object. Defined twice within one ISA (or only in baseline objects) is harmless.
#
# Mergeable = nm type W (weak), V (weak object) or u (GNU unique), plus every COMDAT group
# signature (readelf -g), which also catches a strong 'T' symbol placed in a COMDAT group.
# Not counted: pure data that is the same bytes whatever the flags — DW.ref.* (the EH personality
# pointer every object with unwinding has) and typeinfo objects and names (_ZTI*, _ZTS*).
#
# usage: scripts/check_isa_symbols.sh [--nm NM] [--readelf READELF] [--known FILE]
#                                     (OBJECT... | @LISTFILE)
#   @LISTFILE  one object path per line (or ';'-separated, as CMake writes lists)
#   --known    mangled names (one per line, # comments) reported but not failed on: the
#              integrator's to-do list; a name in it that no longer collides is reported stale.
# Exit 0 clean, 1 on a collision, 2 on usage error.
set -euo pipefail
nm="nm"
readelf="readelf"
known=
objs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --nm) nm=$2; shift 2 ;;
    --readelf) readelf=$2; shift 2 ;;
    --known) known=$2; shift 2 ;;
    @*) while IFS= read -r line; do
          IFS=';' read -r -a parts <<< "$line"
          for p in "${parts[@]}"; do [ -n "$p" ] && objs+=("$p"); done
        done < "${1#@}"
        shift ;;
    -h|--help) sed -n '2,/^# Exit/p' "$0"; exit 0 ;;
    *) objs+=("$1"); shift ;;
  esac
done
[ ${#objs[@]} -gt 0 ] || { echo "check_isa_symbols: no object files given" >&2; exit 2; }

# The ISA of an object is the folder it sits in (CMake mirrors kernels/<folder>/x.cc as
# rvk_objects.dir/<folder>/x.cc.o), so only the object's own parent folder counts.
isa_of() {
  local dir
  dir=$(basename "$(dirname "$1")")
  case "$dir" in
    ssse3|avx2|avx512|neon) echo "$dir" ;;
    *) echo baseline ;;
  esac
}

tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
n_isa=0
for o in "${objs[@]}"; do
  [ -f "$o" ] || { echo "check_isa_symbols: missing object $o" >&2; exit 2; }
  isa=$(isa_of "$o")
  [ "$isa" = baseline ] || n_isa=$((n_isa + 1))
  {
    "$nm" --defined-only -P "$o" | awk '$2 ~ /^[WVu]$/ { print $1 }'
    # "COMDAT group section [    1] `.group' [_ZN...] contains 2 sections:"
    "$readelf" -gW "$o" | sed -n 's/^COMDAT group section \[ *[0-9]*\] `[^'"'"']*'"'"' \[\([^]]*\)\].*/\1/p'
  } | { grep -Ev '^(DW\.ref\.|_ZTI|_ZTS)' || true; } | sort -u | awk -v isa="$isa" -v obj="$o" '{ print $1 "\t" isa "\t" obj }' >> "$tmp/defs"
done
touch "$tmp/defs"

# symbol -> set of ISAs; a collision is >= 2 distinct ISAs of which one is not baseline.
sort -k1,1 -k2,2 "$tmp/defs" | awk -F'\t' '
  function flush() {
    if (sym != "" && nisa >= 2 && nonbase) print sym "\t" isas "\t" objs
  }
  $1 != sym { flush(); sym = $1; nisa = 0; nonbase = 0; isas = ""; objs = ""; delete seen }
  { if (!($2 in seen)) { seen[$2] = 1; nisa++; isas = isas (isas ? "," : "") $2; if ($2 != "baseline") nonbase = 1 }
    objs = objs (objs ? " " : "") $3 }
  END { flush() }' > "$tmp/collisions"

touch "$tmp/known"
if [ -n "$known" ]; then sed -e 's/#.*//' -e 's/[[:space:]]*$//' -e '/^$/d' "$known" | sort -u > "$tmp/known"; fi
demangle() { if command -v c++filt >/dev/null; then c++filt "$1"; else echo "$1"; fi; }

new=0; old=0
while IFS=$'\t' read -r sym isas where; do
  if grep -qxF "$sym" "$tmp/known"; then
    old=$((old + 1)); tag="known"
  else
    new=$((new + 1)); tag="COLLISION"
  fi
  echo "$tag [$isas] $(demangle "$sym")"
  echo "    $sym"
  for w in $where; do echo "    in $w"; done
done < "$tmp/collisions"
cut -f1 "$tmp/collisions" | sort -u > "$tmp/hit"
stale=$(comm -23 "$tmp/known" "$tmp/hit" | wc -l)
[ "$stale" -eq 0 ] || { echo "stale entries in $known (no longer collide; delete them):"; comm -23 "$tmp/known" "$tmp/hit" | sed 's/^/    /'; }

echo "isa symbols: ${#objs[@]} objects ($n_isa ISA), $(cut -f1 "$tmp/defs" | sort -u | wc -l) mergeable symbols, $new collisions, $old known"
if [ "$n_isa" -eq 0 ]; then echo "isa symbols: no ISA objects in this build (portable-only): nothing to compare"; fi
[ "$new" -eq 0 ] || { echo "FAIL: inline/template symbols defined both in an ISA object and elsewhere (see above):" \
  "make them static / unnamed-namespace / constexpr, or keep the code in one ISA"; exit 1; }

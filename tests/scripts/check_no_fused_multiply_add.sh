#!/bin/sh
# Fails if a binary holds a fused multiply-add instruction (x86-64: vfmadd, vfmsub,
# vfnmadd, vfnmsub, vfmaddsub, vfmsubadd). The build turns contraction off
# (-ffp-contract=off, -fno-tree-slp-vectorize; see CMakeLists.txt) so that a result's
# bits depend on the source alone, not on what the compiler fused around an edit.
#   check_no_fused_multiply_add.sh BINARY
set -eu
binary=$1
if ! command -v objdump >/dev/null 2>&1; then
  echo "SKIPPED: objdump not found"
  exit 0
fi
found=$(objdump -d --no-show-raw-insn "$binary" |
  awk '/^[0-9a-f]+ <.*>:$/ { name = $2; next }
       /\tvf(n)?m(add|sub)/ { print name }' | sort | uniq -c)
if [ -n "$found" ]; then
  echo "$binary: fused multiply-add instructions in:"
  echo "$found" | sed 's/[<>:]//g'
  exit 1
fi
echo "$binary: no fused multiply-add instruction"

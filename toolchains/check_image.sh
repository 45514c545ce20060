#!/usr/bin/env bash
# check_image.sh IMAGE.elf BOARD FLASH_BUDGET RAM_BUDGET
# The mechanical flight rules, applied to a linked board image:
#  1. no heap:        malloc & co., operator new/delete, sbrk
#  2. no exceptions:  __cxa_throw/allocate_exception, personality routines, _Unwind_*
#  3. no RTTI:        typeinfo objects/names, dynamic_cast support
#  4. ADCS1 only:     no floating-point routine at all (soft-float helpers, conversions,
#                     compares, libm) — ADCS1 is fixed point by design
#  5. flash (text+data) and RAM (data+bss+stack) within the board budget
# Prints a one-line size report (also saved as IMAGE.elf.size.txt); on a violation prints the
# offending symbols, deletes the image (so nothing can flash or run it) and exits 1.
set -euo pipefail
elf=$1 board=$2 flash_budget=$3 ram_budget=$4
nm=arm-none-eabi-nm
size=arm-none-eabi-size

syms=$($nm "$elf" | awk '{print $NF}' | sort -u)
fail=0
report() { # rule, regex
  local hits
  hits=$(grep -E "$2" <<<"$syms" || true)
  if [ -n "$hits" ]; then
    echo "IMAGE CHECK FAILED ($board): $1 — $(echo "$hits" | tr '\n' ' ')"
    fail=1
  fi
}
report "heap use" '^(_?_?malloc(_r)?|_?_?free(_r)?|_?calloc(_r)?|_?realloc(_r)?|_sbrk(_r)?|_Zn[wa][jm]|_Zd[la]Pv.*|_malloc_r|_free_r)$'
report "exception support" '^(__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__cxa_end_catch|__gxx_personality_v0|_Unwind_Resume|__cxa_rethrow)$'
report "RTTI" '^(_ZTI.*|_ZTS.*|__dynamic_cast|__cxa_bad_cast|__cxa_bad_typeid)$'
if [ "$board" = adcs1 ]; then
  report "floating point on ADCS1" '^(__aeabi_([fd](add|sub|rsub|mul|div|neg|cmp[a-z]*|2[a-z0-9]+)|u?l?i?2[fd]|c[fd]r?cmp[a-z]*)|__(add|sub|mul|div|neg)[sd]f3|__(fix|fixuns)[sd]f[sdt]i|__float(un)?[sdt]i[sd]f|__extendsfdf2|__truncdfsf2|__(eq|ne|lt|le|gt|ge|unord|cmp)[sd]f2|(sin|cos|tan|asin|acos|atan|atan2|sqrt|exp|log|pow|fabs|floor|ceil|fmod|hypot)f?)$'
fi

read -r flash ram stack < <($size -A "$elf" | awk '
  $1==".isr_vector"||$1==".text"||$1==".ARM.exidx"||$1==".init_array"{f+=$2}
  $1==".data"{f+=$2; r+=$2}
  $1==".bss"{r+=$2}
  $1==".stack"{r+=$2; s=$2}
  END{print f+0, r+0, s+0}')
pct() { echo $(( ($1 * 1000 / $2 + 5) / 10 )); }
line="$board image $(basename "$elf"): flash $flash / $flash_budget B ($(pct "$flash" "$flash_budget") %), RAM $ram / $ram_budget B ($(pct "$ram" "$ram_budget") %, incl. stack $stack B)"
echo "$line" | tee "$elf.size.txt"
if [ "$flash" -gt "$flash_budget" ]; then echo "IMAGE CHECK FAILED ($board): flash over budget"; fail=1; fi
if [ "$ram" -gt "$ram_budget" ]; then echo "IMAGE CHECK FAILED ($board): RAM over budget"; fail=1; fi
if [ "$fail" != 0 ]; then
  rm -f "$elf"
  exit 1
fi

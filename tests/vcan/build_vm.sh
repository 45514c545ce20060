#!/usr/bin/env bash
# Build a tiny x86-64 initramfs that runs tests on a real Linux vcan0 inside QEMU, for
# build machines whose own kernel has no CAN (docs/VCAN.md).
#
#   tests/vcan/build_vm.sh [-o OUT_DIR] [-s TEST_SCRIPT]... [BINARY...]
#
# Kernel: the Debian package linux-image-amd64 depends on, fetched once with
# `apt-get download` and cached (with the extracted vmlinuz and CAN modules) under
# $ADCS_VM_CACHE (default <repo>/build/vm). Reruns skip the download and extraction.
# Initramfs: busybox-static, iproute2's ip, can-utils' cansend/candump, the BINARYs (in
# /opt/bin, found on PATH) with the shared libraries ldd lists, and the TEST_SCRIPTs
# (default vm_roundtrip.sh; several -s run in the order given, all must exit 0). /init loads can, can-raw, can-dev, vcan, creates vcan0, runs /test.sh, prints
# "VCAN-RESULT: PASS" or "VCAN-RESULT: FAIL <reason>" and powers off.
# Output: OUT_DIR/initrd.gz (default $ADCS_VM_CACHE/default); vmlinuz stays in the cache.
# Needs: apt-get, dpkg-deb, busybox-static, cpio, gzip, can-utils, iproute2, xz-utils.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
cache=${ADCS_VM_CACHE:-$repo/build/vm}
out=$cache/default
scripts=()

die() { echo "build_vm.sh: $*" >&2; exit 1; }

while getopts "o:s:" opt; do
  case $opt in
    o) out=$OPTARG ;;
    s) scripts+=("$OPTARG") ;;
    *) die "usage: build_vm.sh [-o OUT_DIR] [-s TEST_SCRIPT]... [BINARY...]" ;;
  esac
done
shift $((OPTIND - 1))
[ ${#scripts[@]} -gt 0 ] || scripts=("$here/vm_roundtrip.sh")
for s in "${scripts[@]}"; do [ -f "$s" ] || die "test script '$s' not found"; done
for tool in apt-cache apt-get dpkg-deb cpio gzip ldd; do
  command -v "$tool" >/dev/null || die "missing tool '$tool'"
done
busybox=/bin/busybox
if [ ! -x "$busybox" ] || ldd "$busybox" >/dev/null 2>&1; then
  die "$busybox is missing or not static: install busybox-static"
fi

modules="net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko"

kernel_package() {
  apt-cache depends linux-image-amd64 2>/dev/null |
    awk '/Depends: linux-image-[0-9]/ { print $2; exit }'
}

# Fetch and unpack the kernel once; the lock serialises concurrent builds.
fetch_kernel() {
  local kdir=$cache/kernel pkg deb tmp m f
  [ -f "$kdir/READY" ] && return 0
  pkg=$(kernel_package)
  if [ -z "$pkg" ]; then
    echo "build_vm.sh: apt-get update (package lists missing)" >&2
    apt-get update -qq >&2 || die "apt-get update failed"
    pkg=$(kernel_package)
  fi
  [ -n "$pkg" ] || die "cannot resolve the package linux-image-amd64 depends on"
  mkdir -p "$cache/deb"
  deb=$(find "$cache/deb" -name "${pkg}_*.deb" | head -n1)
  if [ -z "$deb" ]; then
    echo "build_vm.sh: apt-get download $pkg" >&2
    (cd "$cache/deb" && apt-get download "$pkg" >&2) || die "apt-get download $pkg failed"
    deb=$(find "$cache/deb" -name "${pkg}_*.deb" | head -n1)
    [ -n "$deb" ] || die "apt-get download $pkg produced no .deb"
  fi
  tmp=$(mktemp -d "$cache/extract.XXXXXX")
  local patterns=("./boot/vmlinuz-*")
  for m in $modules; do patterns+=("*/kernel/$m*"); done
  if ! dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$tmp" --wildcards "${patterns[@]}"; then
    rm -rf "$tmp" "$deb"
    die "extracting $deb failed (deleted it: rerun to download again)"
  fi
  rm -rf "$kdir" && mkdir -p "$kdir"
  cp "$tmp"/boot/vmlinuz-* "$kdir/vmlinuz"
  for m in $modules; do
    f=$(find "$tmp" -path "*/kernel/$m*" | head -n1)
    [ -n "$f" ] || die "module $m not in $deb"
    case $f in  # busybox insmod may not decompress: do it here
      *.ko) cp "$f" "$kdir/" ;;
      *.ko.xz) xz -dc "$f" >"$kdir/$(basename "$m")" ;;
      *.ko.zst) zstd -dcq "$f" >"$kdir/$(basename "$m")" ;;
      *.ko.gz) gzip -dc "$f" >"$kdir/$(basename "$m")" ;;
      *) die "unknown module compression: $f" ;;
    esac
  done
  rm -rf "$tmp"
  echo "$pkg $(basename "$deb")" >"$kdir/READY"
}

# Copy an executable and every library ldd lists, keeping the library paths.
copy_with_libs() {
  local bin=$1 dest=$2 lib
  cp -L "$bin" "$root/$dest/"
  for lib in $(ldd "$bin" 2>/dev/null | grep -o '/[^ ]*' || true); do
    [ -e "$root$lib" ] && continue
    mkdir -p "$root$(dirname "$lib")"
    cp -L "$lib" "$root$lib"
  done
}

mkdir -p "$cache"
exec 9>"$cache/.lock"
flock 9
fetch_kernel
flock -u 9

root=$out/root
rm -rf "$root" && mkdir -p "$root"/{bin,sbin,usr/bin,usr/sbin,dev,proc,sys,tmp,etc,opt/bin,lib/modules/can}
cp "$busybox" "$root/bin/busybox"
ln -s busybox "$root/bin/sh"
for m in $modules; do cp "$cache/kernel/$(basename "$m")" "$root/lib/modules/can/"; done
ip_bin=$(command -v ip) || die "iproute2 'ip' not found"
for tool in "$ip_bin" "$(command -v cansend)" "$(command -v candump)"; do
  [ -x "$tool" ] || die "missing $tool (can-utils, iproute2)"
  copy_with_libs "$tool" opt/bin
done
for b in "$@"; do
  [ -x "$b" ] || die "test binary '$b' not found or not executable"
  copy_with_libs "$b" opt/bin
done
# /test.sh runs the scripts in order and stops at the first failure.
mkdir -p "$root/tests"
{
  echo '#!/bin/sh'
  n=0
  for s in "${scripts[@]}"; do
    n=$((n + 1))
    name=$(printf '%02d-%s' "$n" "$(basename "$s")")
    cp "$s" "$root/tests/$name"
    echo "sh /tests/$name || { echo \"VCAN: $name failed\"; exit 1; }"
  done
} >"$root/test.sh"
cp "$here/vm_init.sh" "$root/init"
chmod +x "$root/init" "$root/test.sh"
(cd "$root" && find . -print0 | cpio --null -o -H newc --quiet | gzip -1) >"$out/initrd.gz.tmp"
mv "$out/initrd.gz.tmp" "$out/initrd.gz"
ln -sf "$cache/kernel/vmlinuz" "$out/vmlinuz"
echo "build_vm.sh: $out/initrd.gz ($(du -h "$out/initrd.gz" | cut -f1)), kernel $(cut -d' ' -f1 "$cache/kernel/READY")"

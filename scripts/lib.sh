# Shared functions of ./adcs (sourced). Set-up, builds, QEMU runs.

# Debian packages the project needs, by purpose.
ADCS_PKGS_BUILD="cmake ninja-build g++ clang libclang-rt-14-dev clang-tidy cppcheck"
ADCS_PKGS_LIBS="libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev"
ADCS_PKGS_TARGET="gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm"
ADCS_PKGS_PY="python3 python3-matplotlib python3-numpy python3-sgp4 python3-erfa"
ADCS_PKGS_CAN="can-utils qemu-system-x86 busybox-static cpio iproute2"
ADCS_PKGS="$ADCS_PKGS_BUILD $ADCS_PKGS_LIBS $ADCS_PKGS_TARGET $ADCS_PKGS_PY $ADCS_PKGS_CAN"

die() { # message, hint
  echo "adcs: $1" >&2
  [ -n "${2:-}" ] && echo "  $2" >&2
  exit 2
}

step() { printf '\n==> %s\n' "$*"; }

adcs_missing_packages() {
  local missing="" p
  for p in $ADCS_PKGS; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing="$missing $p"
    fi
  done
  echo "${missing# }"
}

adcs_setup() {
  command -v dpkg-query >/dev/null || die "this is not a Debian machine (no dpkg-query)" \
    "install by hand: $ADCS_PKGS"
  local missing
  missing=$(adcs_missing_packages)
  if [ -z "$missing" ]; then
    [ "${1:-}" = "--quiet" ] || echo "adcs setup: all packages present"
    return 0
  fi
  echo "adcs setup: installing missing Debian packages: $missing"
  if [ "$(id -u)" != 0 ]; then
    die "setup needs root to install packages" "run: sudo apt-get update && sudo apt-get install -y $missing"
  fi
  if ! DEBIAN_FRONTEND=noninteractive apt-get update -qq \
     || ! DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing; then
    die "apt-get could not install the packages (no network or no Debian mirror?)" \
        "the project needs exactly: $missing"
  fi
  missing=$(adcs_missing_packages)
  [ -z "$missing" ] || die "still missing after apt-get: $missing" "install them by hand"
}

adcs_ensure_setup() { adcs_setup --quiet; }

# adcs_build [PRESET...]: configure (once) and build each preset into build/PRESET.
adcs_build() {
  local presets=("$@")
  [ ${#presets[@]} -gt 0 ] || presets=(host-debug host-release adcs1 adcs2)
  local p
  for p in "${presets[@]}"; do
    case "$p" in
      host-debug|host-release|host-clang|adcs1|adcs2) ;;
      *) die "unknown build preset '$p'" "presets: host-debug host-release host-clang adcs1 adcs2";;
    esac
    step "build $p"
    if [ ! -f "build/$p/build.ninja" ]; then
      cmake --preset "$p" >"build-$p.configure.log" 2>&1 || { cat "build-$p.configure.log"; rm -f "build-$p.configure.log"; die "configure of $p failed"; }
      rm -f "build-$p.configure.log"
    fi
    cmake --build "build/$p" -j "$JOBS"
  done
}

# adcs_build_target PRESET TARGET: configure (once) and build one target of a preset.
adcs_build_target() {
  local p=$1 target=$2
  step "build $p ($target)"
  if [ ! -f "build/$p/build.ninja" ]; then
    cmake --preset "$p" >"build-$p.configure.log" 2>&1 || { cat "build-$p.configure.log"; rm -f "build-$p.configure.log"; die "configure of $p failed"; }
    rm -f "build-$p.configure.log"
  fi
  cmake --build "build/$p" -j "$JOBS" --target "$target"
}

# adcs_qemu BOARD ELF [APPEND] [EXTRA QEMU ARGS...]: run a board image, print its output,
# return QEMU's exit status (the image's). 120 s wall-clock guard against a hung image.
adcs_qemu() {
  local board=$1 elf=$2 append=${3:-}
  shift 3 || shift $#
  local machine
  case "$board" in
    adcs1) machine=microbit ;;
    adcs2) machine=mps2-an386 ;;
    *) die "unknown board '$board'" "boards: adcs1 adcs2" ;;
  esac
  [ -f "$elf" ] || die "no image $elf" "build it with ./adcs build $board"
  timeout 120 qemu-system-arm -machine "$machine" -nographic -monitor none -serial none \
    -semihosting-config enable=on,target=native -kernel "$elf" -append "$append" "$@" 2>&1
}

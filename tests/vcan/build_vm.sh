#!/usr/bin/env bash
# Builds (or reuses) the kernel + initramfs of the small qemu VM that tests/vcan/run_in_vm.sh boots to run real
# SocketCAN tests on a vcan0 (the CI host kernel has no CAN: socket(AF_CAN) fails with EAFNOSUPPORT).
#
# Usage: tests/vcan/build_vm.sh OUT_DIR [ITEM...]
#   ITEM = HOST_PATH[=GUEST_PATH]   an extra file or directory to put in the image. An ELF program (or library)
#                                   is copied with every shared library `ldd` lists for it, at the same path;
#                                   a directory is copied recursively (no ldd), without C/C++ sources and
#                                   CMake files. GUEST_PATH defaults to the host's absolute path.
#        --shipsim BUILD_DIR        shorthand for the standard shipsim set (see tests/vcan/README.md):
#                                     BUILD_DIR/bin/shipsim=/shipsim/bin/shipsim
#                                     <repo>/config=/shipsim/config
#                                     <repo>/tests/testdata=/shipsim/tests/testdata
#
# Output (in OUT_DIR): vmlinuz, initrd.gz, kernel-release, manifest (what the image holds).
# Caches, so a second call with the same inputs does nothing:
#   OUT_DIR/deb/linux-image-*.deb  the Debian kernel package (`apt-get download`, the version
#                                  `apt-cache depends linux-image-amd64` names)
#   OUT_DIR/kernel/                `dpkg -x` of it, pruned to boot/ and the CAN modules
#   OUT_DIR/initrd.gz              rebuilt only when the manifest (inputs, their sizes and mtimes) changes
# Needs: apt-get, dpkg, cpio, gzip, busybox-static, can-utils (tools/setup installs them). Run by any user that
# can write OUT_DIR; no root needed (apt-get download needs no root).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)

die() { echo "build_vm: $*" >&2; exit 1; }
log() { [[ -n ${VCAN_QUIET:-} ]] || echo "build_vm: $*" >&2; }

(($# >= 1)) || die "usage: $0 OUT_DIR [HOST_PATH[=GUEST_PATH] | --shipsim BUILD_DIR]..."
mkdir -p "$1"
out=$(cd "$1" && pwd)
shift

# Modules, in load order (vcan needs can-dev: "Unknown symbol" without it).
modules=(net/can/can.ko net/can/can-raw.ko drivers/net/can/dev/can-dev.ko drivers/net/can/vcan.ko)
# Programs from the host put in every image (besides busybox).
base_programs=(/usr/bin/cansend /usr/bin/candump /usr/bin/cangen)  # cangen: the babbling node of the fault test

items=()
while (($#)); do
  case $1 in
    --shipsim)
      (($# >= 2)) || die "--shipsim needs BUILD_DIR"
      bdir=$(cd "$2" && pwd) || die "no build dir $2"
      [[ -x $bdir/bin/shipsim ]] || die "$bdir/bin/shipsim missing: ninja -C $bdir shipsim"
      items+=("$bdir/bin/shipsim=/shipsim/bin/shipsim" "$repo/config=/shipsim/config"
              "$repo/tests/testdata=/shipsim/tests/testdata")
      shift 2 ;;
    *) items+=("$1"); shift ;;
  esac
done

for t in apt-get apt-cache dpkg cpio gzip ldd; do
  command -v "$t" >/dev/null || die "$t not found (run tools/setup)"
done
busybox=""
for b in /bin/busybox /usr/bin/busybox; do
  if [[ -x $b ]] && ! ldd "$b" >/dev/null 2>&1; then busybox=$b; break; fi   # static: ldd fails
done
[[ -n $busybox ]] || die "no static busybox (apt-get install busybox-static)"
for p in "${base_programs[@]}"; do [[ -x $p ]] || die "$p missing (apt-get install can-utils)"; done

# One build at a time per OUT_DIR (ctest -j may start several vcan tests at once).
exec 9>"$out/.lock"
flock 9

# --- 1. the kernel: apt-get download + dpkg -x, cached --------------------------------------------------------
kpkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ && !k {k = $2} END {print k}')  # awk reads to the end: no SIGPIPE
if [[ -z $kpkg ]]; then
  # No apt lists (offline, or `apt-get update` never ran): reuse whatever is cached.
  kpkg=$(cat "$out/kernel/.package" 2>/dev/null || true)
  [[ -n $kpkg ]] || die "apt-cache depends linux-image-amd64 names no kernel (run apt-get update)"
  log "apt-cache names no kernel; using the cached $kpkg"
fi
stamp="$kpkg ${modules[*]}"
if [[ ! -f $out/kernel/.stamp || $(cat "$out/kernel/.stamp") != "$stamp" ]]; then
  mkdir -p "$out/deb"
  deb=$(ls "$out"/deb/"${kpkg}"_*_amd64.deb 2>/dev/null | head -n1 || true)
  if [[ -z $deb ]]; then
    log "downloading $kpkg"
    mkdir -p "$out/deb/new"
    (cd "$out/deb/new" || exit; apt-get download -q "$kpkg" 2>&1 | grep -v "unsandboxed as root" >&2 || true)
    deb=$(ls "$out"/deb/new/"${kpkg}"_*_amd64.deb 2>/dev/null | head -n1 || true)
    if [[ -z $deb ]]; then
      rm -rf "$out/deb/new"
      # Offline, or the mirror moved on: keep using the kernel already extracted, if any.
      [[ -f $out/kernel/.release ]] || die "apt-get download $kpkg failed"
      log "apt-get download $kpkg failed; keeping the cached kernel $(cat "$out/kernel/.package")"
      kpkg=$(cat "$out/kernel/.package")
      stamp=$(cat "$out/kernel/.stamp")
    else
      rm -f "$out"/deb/*.deb
      mv "$deb" "$out/deb/"
      rm -rf "$out/deb/new"
      deb="$out/deb/$(basename "$deb")"
    fi
  fi
fi
if [[ ! -f $out/kernel/.stamp || $(cat "$out/kernel/.stamp") != "$stamp" ]]; then
  log "extracting $(basename "$deb")"
  rm -rf "$out/kernel" "$out/kernel.tmp"
  dpkg -x "$deb" "$out/kernel.tmp"
  # Keep only what the VM needs (the full tree is 400 MB): boot/ and the CAN modules.
  krel=$(ls "$out/kernel.tmp/lib/modules" | head -n1)
  kmod="$out/kernel.tmp/lib/modules/$krel/kernel"
  mkdir -p "$out/kernel.tmp/keep"
  for m in "${modules[@]}"; do
    [[ -f $kmod/$m ]] || die "$krel has no $m"
    install -D -m 0644 "$kmod/$m" "$out/kernel.tmp/keep/lib/modules/$krel/kernel/$m"
  done
  mv "$out/kernel.tmp/boot" "$out/kernel.tmp/keep/boot"
  mv "$out/kernel.tmp/keep" "$out/kernel"
  rm -rf "$out/kernel.tmp"
  echo "$krel" >"$out/kernel/.release"
  echo "$kpkg" >"$out/kernel/.package"
  echo "$stamp" >"$out/kernel/.stamp"
fi
krel=$(cat "$out/kernel/.release")
vmlinuz="$out/kernel/boot/vmlinuz-$krel"
[[ -f $vmlinuz ]] || die "no $vmlinuz"
ln -sfn "kernel/boot/vmlinuz-$krel" "$out/vmlinuz"
echo "$krel" >"$out/kernel-release"

# --- 2. the initramfs --------------------------------------------------------------------------------------------
# The file list: "GUEST_PATH<TAB>HOST_PATH<TAB>kind" lines (kind: file, dir).
declare -A seen=()
list=()
add_file() {  # guest host
  [[ -n ${seen[$1]:-} ]] && return 0
  seen[$1]=1
  list+=("$1"$'\t'"$2"$'\t'file)
}
add_elf() {  # guest host: the program and what ldd lists for it
  add_file "$1" "$2"
  local line lib
  while read -r line; do
    case $line in
      *"=> not found"*) die "$2: ${line%% =>*} not found by ldd" ;;
      *"=> /"*) lib=${line#*=> }; lib=${lib%% (*} ;;
      /*) lib=${line%% (*} ;;
      *) continue ;;   # linux-vdso, statically linked
    esac
    add_file "$lib" "$lib"
  done < <(ldd "$2" 2>/dev/null || true)
}
is_elf() { [[ $(head -c4 "$1" 2>/dev/null | od -An -c | tr -d ' ') == '177ELF' ]]; }

add_file /bin/busybox "$busybox"
for p in "${base_programs[@]}"; do add_elf "$p" "$p"; done
for m in "${modules[@]}"; do add_file "/lib/modules/$krel/kernel/$m" "$out/kernel/lib/modules/$krel/kernel/$m"; done
for it in "${items[@]}"; do
  host=${it%%=*}
  [[ -e $host ]] || die "$host does not exist"
  host=$(cd "$(dirname "$host")" && pwd)/$(basename "$host")
  guest=$host
  [[ $it == *=* ]] && guest=${it#*=}
  [[ $guest == /* ]] || die "guest path $guest must be absolute"
  if [[ -d $host ]]; then
    [[ -n ${seen[$guest]:-} ]] || { seen[$guest]=1; list+=("$guest"$'\t'"$host"$'\t'dir); }
  elif is_elf "$host"; then
    add_elf "$guest" "$host"
  else
    add_file "$guest" "$host"
  fi
done

# The files of a directory item, from inside it: all but C/C++ sources and CMake files (config/ holds the loader's
# sources next to the YAML the guest needs).
dir_files() {
  find . -type f ! -name '*.cc' ! -name '*.cpp' ! -name '*.h' ! -name '*.hpp' ! -name 'CMakeLists.txt' \
    ! -name '*.cmake' "$@"
}

# The manifest: the file list with sizes and mtimes (directories: every file in them), plus this script and the
# /init template, so any change in an input rebuilds the image.
manifest() {
  local e g h k
  for e in "${list[@]}"; do
    IFS=$'\t' read -r g h k <<<"$e"
    if [[ $k == dir ]]; then
      echo "$g <- $h/"
      (cd "$h" && dir_files -printf '  %p %s %T@\n' | LC_ALL=C sort)
    else
      stat -L -c "$g <- $h %s %Y" "$h"
    fi
  done
  sha256sum "$here/build_vm.sh" "$here/init.sh"
}
new_manifest=$(manifest)
if [[ -f $out/initrd.gz && -f $out/manifest && $(cat "$out/manifest") == "$new_manifest" ]]; then
  log "up to date: $out/initrd.gz ($(du -h "$out/initrd.gz" | cut -f1))"
  exit 0
fi

log "building $out/initrd.gz"
root="$out/root.tmp"
rm -rf "$root"
mkdir -p "$root"/{bin,sbin,dev,proc,sys,tmp,run,etc,root,usr/bin,usr/sbin}
for e in "${list[@]}"; do
  IFS=$'\t' read -r g h k <<<"$e"
  mkdir -p "$root$(dirname "$g")"
  if [[ $k == dir ]]; then
    mkdir -p "$root$g"
    (cd "$h" && dir_files -print0 | cpio -0 -p -d -m -L --quiet "$root$g")
  else
    cp --dereference --preserve=mode "$h" "$root$g"   # follows /etc/alternatives symlinks (libblas, liblapack)
  fi
done
# busybox applets as symlinks, except where a real program is already there.
for a in $("$busybox" --list-full); do
  [[ -e $root/$a || -L $root/$a ]] || ln -s /bin/busybox "$root/$a"
done
# /lib64 and /lib exist because of the dynamic loader and libc; keep the usual merged-/usr view for programs that
# look in /usr/lib.
[[ -e $root/usr/lib ]] || ln -s ../lib "$root/usr/lib"
install -m 0755 "$here/init.sh" "$root/init"
echo "root:x:0:0:root:/root:/bin/sh" >"$root/etc/passwd"
echo "root:x:0:" >"$root/etc/group"
echo "shipsim-vcan" >"$root/etc/hostname"
sed -i "s|@KREL@|$krel|" "$root/init"
mknod -m 600 "$root/dev/console" c 5 1 2>/dev/null || true   # needs root; devtmpfs provides it otherwise
(cd "$root" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc -R 0:0 --quiet | gzip -6 -n) >"$out/initrd.gz.tmp"
mv "$out/initrd.gz.tmp" "$out/initrd.gz"
rm -rf "$root"
printf '%s\n' "$new_manifest" >"$out/manifest"
log "built $out/initrd.gz ($(du -h "$out/initrd.gz" | cut -f1)), kernel $krel"

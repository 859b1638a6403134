#!/usr/bin/env bash
# deb_test.sh BUILD [SRC]: build the three Debian packages with CPack -- libdragon0
# (the shared library), libdragon-dev (headers, static library, pkg-config and CMake
# files) and dragon (the commands) -- check each one's control fields and contents,
# then use them from a clean root as a machine with only these packages would:
# pkg-config with PKG_CONFIG_LIBDIR limited to that root and the system's own
# folders, a C consumer linked shared and static, a CMake consumer of
# dragon::dragon and dragon::dragon_static, and the packaged commands.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SRC=$(cd "${2:-$BUILD/..}" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
(cd "$BUILD" && cpack -G DEB -B "$T" >"$T/cpack.log") || { cat "$T/cpack.log"; exit 1; }
version=$(sed -n 's/^#define DRAGON_VERSION_STRING "\(.*\)"/\1/p' "$BUILD/include/dragon/version.h")
lib=$T/libdragon0_${version}_amd64.deb dev=$T/libdragon-dev_${version}_amd64.deb bin=$T/dragon_${version}_amd64.deb
for d in "$lib" "$dev" "$bin"; do
  [ -f "$d" ] || fail "no $(basename "$d") (cpack made: $(cd "$T" && ls *.deb | tr '\n' ' '))"
  echo "built $(basename "$d") ($(du -k "$d" | cut -f1) KiB): $(dpkg-deb -f "$d" Section), Maintainer: $(dpkg-deb -f "$d" Maintainer)"
  m=$(dpkg-deb -f "$d" Maintainer)
  case "$m" in *localhost*|"") fail "$(basename "$d"): no real Maintainer ($m)";; esac
  dpkg-deb -c "$d" | awk '{print $6}' | grep -v '/$' > "$d.contents"
done
has() { grep -q "$2" "$1.contents" || fail "$(basename "$1") lacks $2"; }
hasnot() { ! grep -q "$2" "$1.contents" || fail "$(basename "$1") holds $2, which belongs elsewhere"; }
depends() { dpkg-deb -f "$1" Depends; }
needs() {  # needs DEB PACKAGE: PACKAGE is among DEB's Depends
  case ", $(depends "$1")," in *", $2 "*|*", $2,"*) ;; *) fail "$(basename "$1") does not depend on $2: $(depends "$1")";; esac
}
# libdragon0: the shared library alone
has "$lib" '/libdragon\.so\.0$'; has "$lib" "/libdragon\.so\.$version\$"; has "$lib" 'doc/libdragon0/copyright$'
hasnot "$lib" '\.h$'; hasnot "$lib" '\.a$'; hasnot "$lib" 'bin/'; hasnot "$lib" '/libdragon\.so$'
for p in libjansson4 libxlsxwriter4 libcairo2 libc6; do needs "$lib" $p; done
# libdragon-dev: headers, the static library, the link, pkg-config, CMake
for f in 'include/dragon\.h$' 'include/dragon/version\.h$' 'include/dragon/output\.h$' '/libdragon\.a$' '/libdragon\.so$' \
         'pkgconfig/dragon\.pc$' 'cmake/dragon/dragonConfig\.cmake$' 'cmake/dragon/dragonTargets\.cmake$' 'doc/libdragon-dev/copyright$'; do
  has "$dev" "$f"
done
hasnot "$dev" '/libdragon\.so\.0'; hasnot "$dev" 'bin/'
needs "$dev" libdragon0
case "$(depends "$dev")" in *"libdragon0 (= $version)"*) ;; *) fail "libdragon-dev must depend on libdragon0 (= $version)";; esac
# every module dragon.pc requires is in a package libdragon-dev depends on
dpkg-deb -x "$dev" "$T/devroot"
pc=$(find "$T/devroot" -name dragon.pc)
for mod in $(sed -n 's/^Requires\(\.private\)\?: *//p' "$pc" | tr ',' ' '); do
  owner=$(dpkg -S "*/pkgconfig/$mod.pc" 2>/dev/null | head -n 1 | cut -d: -f1 || true)
  [ -n "$owner" ] || fail "no package on this machine holds $mod.pc"
  needs "$dev" "${owner%%:*}"
  echo "dragon.pc requires $mod: its $mod.pc is in ${owner%%:*}, which libdragon-dev depends on"
done
# the CMake package names no file of the build machine
! grep -rqE '/usr/lib/x86_64-linux-gnu/lib[a-z]+\.so|/work/|/tmp/' "$T/devroot/usr/lib/cmake" || fail "the CMake package names absolute library or build paths"
# dragon: the commands and what goes with them
for f in 'usr/bin/dragon$' 'usr/bin/dragon-verify$' 'usr/bin/dragon-check$' 'man1/dragon-check\.1\.gz$' 'man1/dragon\.1\.gz$' 'man1/dragon-verify\.1\.gz$' 'completions/dragon$' \
         'completions/dragon-verify$' 'cases/paper-safe-time\.json$' 'doc/dragon/copyright$' 'doc/dragon/NEWS\.md$'; do
  has "$bin" "$f"
done
hasnot "$bin" '\.h$'; hasnot "$bin" 'libdragon\.'
for p in libflint-arb2 libflint17 libgmp10 libmpfr6 libjansson4 libxlsxwriter4 libcairo2 libc6; do needs "$bin" $p; done
# every dependency is a package this machine has (the debs install with apt)
for d in "$lib" "$dev" "$bin"; do
  for p in $(depends "$d" | tr ',' '\n' | sed 's/(.*//; s/|.*//' | tr -d ' '); do
    [ "$p" = libdragon0 ] && continue
    dpkg -s "$p" >/dev/null 2>&1 || fail "$(basename "$d"): dependency $p is not an installable package here"
  done
done
echo "control fields and contents: libdragon0, libdragon-dev, dragon as they should be"
# a clean root with only libdragon0 and libdragon-dev, pkg-config limited to it and the system's folders
R=$T/root
dpkg-deb -x "$lib" "$R"
dpkg-deb -x "$dev" "$R"
libdir=$(dirname "$(find "$R" -name 'libdragon.so.0')")
export PKG_CONFIG_LIBDIR="$libdir/pkgconfig:/usr/lib/x86_64-linux-gnu/pkgconfig:/usr/lib/pkgconfig:/usr/share/pkgconfig"
unset PKG_CONFIG_PATH
flags=$(pkg-config --cflags --libs dragon) || fail "pkg-config --libs dragon fails with PKG_CONFIG_LIBDIR=$PKG_CONFIG_LIBDIR"
echo "pkg-config --cflags --libs dragon: $flags"
cc "$SRC/tests/consumer/consumer.c" $flags -Wl,-rpath,"$libdir" -o "$T/c-shared"
echo "shared consumer: $("$T/c-shared")"
cc "$SRC/tests/consumer/consumer.c" $(pkg-config --cflags dragon) "$libdir/libdragon.a" \
   $(pkg-config --static --libs dragon | sed 's/-ldragon//') -o "$T/c-static"
ldd "$T/c-static" | grep -q libdragon && fail "the static consumer loads libdragon.so"
echo "static consumer: $("$T/c-static")"
cmake -S "$SRC/tests/consumer" -B "$T/cm" -DCMAKE_PREFIX_PATH="$R/usr" -DCMAKE_BUILD_RPATH="$libdir" >"$T/cm.log" || { cat "$T/cm.log"; exit 1; }
cmake --build "$T/cm" >>"$T/cm.log" || { cat "$T/cm.log"; exit 1; }
echo "CMake consumer of dragon::dragon: $("$T/cm/consumer")"
echo "CMake consumer of dragon::dragon_static: $("$T/cm/consumer_static")"
# the commands, from the unpacked dragon package (they link libdragon statically)
dpkg-deb -x "$bin" "$T/broot"
"$T/broot/usr/bin/dragon" --version
"$T/broot/usr/bin/dragon-verify" "$T/broot/usr/share/dragon/cases/paper-safe-time.json" | cut -c1-80
echo "deb test: all checks passed"

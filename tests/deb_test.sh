#!/usr/bin/env bash
# deb_test.sh BUILD: build the Debian package with CPack, show and check its
# control fields (Depends from dpkg-shlibdeps) and contents, then run the packaged
# commands from the unpacked tree.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
(cd "$BUILD" && cpack -G DEB -B "$T" >"$T/cpack.log") || { cat "$T/cpack.log"; exit 1; }
deb=$(ls "$T"/dragon_*.deb)
echo "built $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
dpkg-deb -I "$deb" | grep -E '^ [a-z]|^ (Package|Version|Architecture|Depends|Section|Installed-Size):'
depends=$(dpkg-deb -f "$deb" Depends)
for lib in libflint-arb2 libflint17 libgmp10 libmpfr6 libjansson4 libxlsxwriter4 libcairo2 libc6; do
  case ", $depends" in *", $lib"*) ;; *) echo "Depends lacks $lib: $depends"; exit 1 ;; esac
done
# every dependency is a package this machine has (the deb installs with apt)
for p in $(echo "$depends" | tr ',' '\n' | sed 's/(.*//; s/|.*//' | tr -d ' '); do
  dpkg -s "$p" >/dev/null 2>&1 || { echo "dependency $p is not an installable package here"; exit 1; }
done
dpkg-deb -c "$deb" | awk '{print $6}' > "$T/contents"
for f in ./usr/bin/dragon ./usr/bin/dragon-verify ./usr/share/man/man1/dragon.1.gz ./usr/share/man/man1/dragon-verify.1.gz \
         ./usr/share/dragon/cases/paper-safe-time.json ./usr/include/dragon.h ./usr/share/bash-completion/completions/dragon; do
  grep -qx "$f" "$T/contents" || { echo "the package lacks $f"; exit 1; }
done
grep -q 'pkgconfig/dragon.pc$' "$T/contents" && grep -q 'cmake/dragon/dragonConfig.cmake$' "$T/contents" || { echo "no pc/cmake files"; exit 1; }
echo "contents: $(wc -l < "$T/contents") entries, commands, library, headers, pkg-config, CMake package, man pages, completion, cases"
dpkg-deb -x "$deb" "$T/root"
"$T/root/usr/bin/dragon" --version
LD_LIBRARY_PATH="$T/root/usr/lib" "$T/root/usr/bin/dragon-verify" "$T/root/usr/share/dragon/cases/paper-safe-time.json" | cut -c1-80
echo "deb test: all checks passed"

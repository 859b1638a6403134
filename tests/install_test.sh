#!/usr/bin/env bash
# install_test.sh BUILD SRC: install into a temporary prefix (and a DESTDIR), then
# use what was installed: the two commands, a C consumer through pkg-config, a
# CMake consumer through find_package(dragon), the man pages, bash completion,
# the example cases. Prints one line per check; exits non-zero on the first failure.
set -euo pipefail
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
P=$T/prefix
cmake --install "$BUILD" --prefix "$P" >"$T/install.log"
echo "installed into a temporary prefix: $(find "$P" -type f | wc -l) files"
for f in bin/dragon bin/dragon-verify bin/dragon-check share/man/man1/dragon-check.1.gz include/dragon.h include/dragon/output.h include/dragon/version.h share/man/man1/dragon.1.gz \
         share/man/man1/dragon-verify.1.gz share/bash-completion/completions/dragon \
         share/bash-completion/completions/dragon-verify share/dragon/cases/paper-safe-time.json \
         share/doc/dragon/design.md share/doc/dragon/NEWS.md share/doc/dragon/LICENSE share/doc/dragon/copyright; do
  [ -e "$P/$f" ] || { echo "missing after install: $f"; exit 1; }
done
pc=$(find "$P" -name dragon.pc)
cfg=$(find "$P" -name dragonConfig.cmake)
so=$(find "$P" -name 'libdragon.so*' | head -n 1)
[ -n "$pc" ] && [ -n "$cfg" ] && [ -n "$so" ] && [ -n "$(find "$P" -name libdragon.a)" ] || { echo "missing: pc, cmake config or libraries"; exit 1; }
echo "libraries: $(cd "$(dirname "$so")" && ls libdragon.*)"
# the installed commands
"$P/bin/dragon" --version
"$P/bin/dragon-verify" --version | head -n 1
"$P/bin/dragon-verify" "$P/share/dragon/cases/paper-safe-time.json" | cut -c1-80
# a C consumer through pkg-config (relocatable .pc)
export PKG_CONFIG_PATH=$(dirname "$pc")
libdir=$(pkg-config --variable=libdir dragon)
cc "$SRC/tests/consumer/consumer.c" $(pkg-config --cflags --libs dragon) -Wl,-rpath,"$libdir" -o "$T/consumer-pc"
echo "pkg-config consumer: $("$T/consumer-pc")"
# ... and linked statically
cc "$SRC/tests/consumer/consumer.c" $(pkg-config --cflags dragon) "$libdir/libdragon.a" $(pkg-config --static --libs-only-l dragon | sed 's/-ldragon//') -o "$T/consumer-static"
echo "static consumer: $("$T/consumer-static")"
# a CMake consumer through find_package(dragon)
cmake -S "$SRC/tests/consumer" -B "$T/cmake-consumer" -DCMAKE_PREFIX_PATH="$P" -DCMAKE_BUILD_RPATH="$libdir" >"$T/consumer.log"
cmake --build "$T/cmake-consumer" >>"$T/consumer.log"
echo "CMake consumer (dragon::dragon): $("$T/cmake-consumer/consumer")"
echo "CMake consumer (dragon::dragon_static): $("$T/cmake-consumer/consumer_static")"
# man pages render without warnings
for page in dragon dragon-verify dragon-check; do
  w=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -E UTF-8 -l "$P/share/man/man1/$page.1.gz" 2>&1 >/dev/null || true)
  [ -z "$w" ] || { echo "man $page: $w"; exit 1; }
  echo "man $page: $(LC_ALL=C.UTF-8 MANWIDTH=80 man -l "$P/share/man/man1/$page.1.gz" 2>/dev/null | wc -l) lines, no warnings"
done
# dragon-verify(1) is current: it names every option of dragon-verify --help
page=$(LC_ALL=C.UTF-8 MANWIDTH=200 man -l "$P/share/man/man1/dragon-verify.1.gz" 2>/dev/null)
for o in $("$P/bin/dragon-verify" --help | grep -oE '(^|[][ ,])--[a-z][a-z-]*\b' | sed 's/^[][ ,]//' | sort -u); do
  # a here-string, not a pipe: under pipefail, grep -q leaving at its first match made
  # printf fail with SIGPIPE now and then (a check that failed at random)
  grep -q -- "$o" <<<"$page" || { echo "dragon-verify(1) does not mention $o"; exit 1; }
done
grep -q "dragon $("$P/bin/dragon" --version | cut -d' ' -f2)" <<<"$page" || { echo "dragon-verify(1) is not of this version"; exit 1; }
echo "dragon-verify(1): every option of --help, this version"
# bash completion loads and completes the subcommands
out=$(bash -c "source '$P/share/bash-completion/completions/dragon'; COMP_WORDS=(dragon tr); COMP_CWORD=1; _dragon; echo \${COMPREPLY[*]}")
[ "$out" = "trace" ] || { echo "completion: got '$out'"; exit 1; }
echo "bash completion: dragon tr<TAB> -> $out"
# ... and knows every option each command's --help names
comp() {  # comp FUNCTION WORD...: what completion offers for the last word
  bash -O extglob -c "source '$P/share/bash-completion/completions/dragon'; COMP_WORDS=($(printf "'%s' " "${@:2}")); COMP_CWORD=$(($# - 2)); $1; echo \${COMPREPLY[*]}"
}
opts_of() { "$@" --help | grep -oE '(^|[][ ,])(--[a-z][a-z-]*|-o)\b' | sed 's/^[][ ,]//' | sort -u; }
for c in trace collide pitch uturn maxspeed draw plot animate view solve; do
  offered=" $(comp _dragon dragon $c $([ $c = plot ] && echo margin) -) "
  for o in $(opts_of "$P/bin/dragon" $c); do
    case "$offered" in *" $o "*) ;; *) echo "completion: dragon $c does not offer $o"; exit 1;; esac
  done
done
offered=" $(comp _dragon_verify dragon-verify -) "
for o in $(opts_of "$P/bin/dragon-verify"); do
  case "$offered" in *" $o "*) ;; *) echo "completion: dragon-verify does not offer $o"; exit 1;; esac
done
# folders where a folder is asked for
mkdir -p "$T/cwd/afolder" && touch "$T/cwd/afile.json"
for args in "_dragon dragon solve -o a" "_dragon dragon animate -o a" "_dragon dragon view --certificates a" \
            "_dragon_verify dragon-verify --report a" "_dragon_verify dragon-verify --certificates a" "_dragon_verify dragon-verify --out a"; do
  got=$(cd "$T/cwd" && comp $args)
  [ "$got" = afolder ] || { echo "completion: '$args<TAB>' offers '$got', not the folder alone"; exit 1; }
done
[ "$(cd "$T/cwd" && comp _dragon dragon draw --format p)" = "png pdf" ] || { echo "completion: draw --format"; exit 1; }
echo "bash completion: every option of every command's --help, folders for -o of solve and animate, --certificates, --report, --out"
# a DESTDIR install lays the same files under DESTDIR
DESTDIR="$T/dest" cmake --install "$BUILD" >/dev/null
[ -x "$(find "$T/dest" -path '*/bin/dragon' | head -n 1)" ] || { echo "DESTDIR install has no bin/dragon"; exit 1; }
echo "DESTDIR install: $(find "$T/dest" -type f | wc -l) files"
echo "install test: all checks passed"

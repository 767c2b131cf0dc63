#!/usr/bin/env bash
# The Debian package installed, used, removed and purged in fresh Debian 12 roots.
#   install_test.sh DEB [VARIANT...]
# VARIANT: minbase (debootstrap --variant=minbase: no systemd, so the maintainer scripts take
# their groupadd/useradd path) or systemd (the same plus the systemd package: systemd-sysusers,
# systemd-tmpfiles, systemctl enable); both by default. Each run starts from a copy of a root
# that debootstrap made from deb.debian.org and that is cached in $HOOP_CACHE (default
# ~/.cache/hoopd) for $HOOP_ROOT_MAX_AGE_DAYS (default 7) days, with the .debs apt fetched.
# Needs root (chroot, mount) and, for a root not yet cached or a .deb not yet fetched, the
# network. Exit 0: every check passed; 1: a check failed; 2: it could not run (says why).
set -euo pipefail

deb=${1:?usage: install_test.sh DEB [minbase|systemd]...}
shift
variants=("$@")
[ ${#variants[@]} -gt 0 ] || variants=(minbase systemd)
cache=${HOOP_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/hoopd}
max_age_days=${HOOP_ROOT_MAX_AGE_DAYS:-7}
mirror=http://deb.debian.org/debian
suite=bookworm

say() { printf '[install-test] %s\n' "$*" >&2; }
cannot() {
  say "cannot run: $*"
  exit 2
}
failures=0
fail() {
  say "FAIL ($variant): $*"
  failures=$((failures + 1))
}
pass() { say "ok ($variant): $*"; }
check() {  # check DESCRIPTION COMMAND...: passes when COMMAND succeeds
  local what=$1
  shift
  if "$@"; then pass "$what"; else fail "$what"; fi
}

[ -f "$deb" ] || cannot "no package $deb (tools/dev package builds it)"
deb=$(cd "$(dirname "$deb")" && pwd)/$(basename "$deb")
[ "$(id -u)" -eq 0 ] || cannot "chroot and mount need root (id -u is $(id -u))"
for tool in debootstrap dpkg-deb chroot mount tar; do
  command -v "$tool" >/dev/null 2>&1 ||
    cannot "$tool not found (tools/dev setup installs it: tools/debian-packages.txt)"
done
dpkg-deb --info "$deb" >/dev/null 2>&1 || cannot "$deb is not a Debian package"
for variant in "${variants[@]}"; do
  case $variant in
    minbase | systemd) ;;
    *) cannot "unknown variant '$variant' (minbase or systemd)" ;;
  esac
done
variant=setup
mkdir -p "$cache/apt-archives"

# The fresh root of this run, and what is mounted in it. cleanup unmounts before it deletes,
# and deletes nothing while anything is still mounted there.
root=""
cleanup() {
  [ -n "$root" ] && [ -d "$root" ] || return 0
  if mountpoint -q "$root/proc"; then umount "$root/proc" || umount -l "$root/proc" || true; fi
  if grep -qF " $root/" /proc/mounts; then
    say "still mounted under $root; left in place"
  else
    rm -rf "$root"
  fi
  root=""
}
trap cleanup EXIT
trap 'exit 130' INT TERM

in_root() { chroot "$root" /usr/bin/env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  DEBIAN_FRONTEND=noninteractive "$@"; }
# A fresh directory for a root; /var/tmp (on disk, not a tmpfs that would hold it in RAM).
new_root() {
  root=$(mktemp -d /var/tmp/hoopd-root-XXXXXX)
  # It is the chroot's /: mktemp's 0700 would shut out every user but root (apt's _apt, hoopd).
  chmod 0755 "$root"
}
# A fresh root from a cached tarball (whose "." may carry the 0700 of an older new_root).
unpack_root() {
  new_root
  tar -C "$root" -xf "$1"
  chmod 0755 "$root"
}
mount_proc() { mount -t proc proc "$root/proc"; }
# apt's .debs live in the cache between runs, so that a rerun downloads nothing.
archives_in() { cp -a "$cache/apt-archives/." "$root/var/cache/apt/archives/" 2>/dev/null || true; }
archives_out() { find "$root/var/cache/apt/archives" -maxdepth 1 -name '*.deb' -exec cp -n {} "$cache/apt-archives/" \;; }

fresh_enough() {  # fresh_enough FILE: exists, younger than max_age_days
  [ -f "$1" ] && [ -n "$(find "$1" -mtime "-$max_age_days" 2>/dev/null)" ]
}

# $cache/bookworm-minbase.tar: debootstrap --variant=minbase, with apt's lists, no .debs.
make_minbase() {
  local tar=$cache/$suite-minbase.tar log=$cache/debootstrap.log start=$SECONDS
  fresh_enough "$tar" && return 0
  say "debootstrap $suite (minbase) from $mirror into a new root: a few minutes (log: $log)"
  new_root
  if ! debootstrap --variant=minbase "$suite" "$root" "$mirror" >"$log" 2>&1; then
    tail -n 20 "$log" >&2
    cleanup
    cannot "debootstrap of $suite from $mirror failed (network? the log above, $log)"
  fi
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  # No service of any package starts inside the chroot.
  printf '#!/bin/sh\nexit 101\n' >"$root/usr/sbin/policy-rc.d"
  chmod 0755 "$root/usr/sbin/policy-rc.d"
  mount_proc
  in_root apt-get update -qq || { cleanup; cannot "apt-get update in the new root failed (network?)"; }
  in_root apt-get clean
  umount "$root/proc"
  tar -C "$root" -cf "$tar.new" . && mv "$tar.new" "$tar"
  cleanup
  say "cached $tar in $((SECONDS - start)) s"
}

# $cache/bookworm-systemd.tar: the minbase root plus systemd.
make_systemd() {
  local tar=$cache/$suite-systemd.tar start=$SECONDS
  fresh_enough "$tar" && [ "$tar" -nt "$cache/$suite-minbase.tar" ] && return 0
  say "adding systemd to the $suite root"
  unpack_root "$cache/$suite-minbase.tar"
  mount_proc
  archives_in
  in_root apt-get install -y -qq --no-install-recommends systemd >/dev/null ||
    { cleanup; cannot "apt-get install systemd in the root failed (network?)"; }
  archives_out
  in_root apt-get clean
  umount "$root/proc"
  tar -C "$root" -cf "$tar.new" . && mv "$tar.new" "$tar"
  cleanup
  say "cached $tar in $((SECONDS - start)) s"
}

# Every path in the root but the ones that change by themselves (apt, dpkg, logs, caches),
# for "what did the package leave".
snapshot() {
  (cd "$root" && find . -xdev \( -path ./proc -o -path ./sys -o -path ./dev -o -path ./tmp \
    -o -path ./var/cache -o -path ./var/lib/dpkg -o -path ./var/lib/apt -o -path ./var/log \) \
    -prune -o -print | LC_ALL=C sort)
}

# dpkg's view of hoopd in the root: a field of its status entry, empty once it is purged.
pkg_field() { in_root dpkg-query -W -f="\${$1}\n" hoopd 2>/dev/null || true; }
pkg_status() { pkg_field Status; }

field() {  # field NAME FILE KEY: the KEY-th field of NAME's line in /etc/FILE
  awk -F: -v n="$1" -v k="$3" '$1 == n { print $k }' "$root/etc/$2"
}

run_variant() {
  local start=$SECONDS out
  say "$variant: a fresh root from $cache/$suite-$variant.tar"
  unpack_root "$cache/$suite-$variant.tar"
  mount_proc
  archives_in

  # The package's Depends first, by name: dpkg -i then checks their versions, so a wrong or
  # missing dependency fails the install below.
  local depends names
  depends=$(dpkg-deb -f "$deb" Depends)
  if [ -n "$depends" ]; then pass "Depends: $depends"; else fail "the package has no Depends"; fi
  names=$(tr ',' '\n' <<<"$depends" | sed -E 's/\|.*//; s/\(.*\)//; s/[[:space:]]//g' | sed '/^$/d')
  # shellcheck disable=SC2086 # one word per package
  in_root apt-get install -y -qq --no-install-recommends $names >/dev/null ||
    cannot "apt-get install of the Depends failed (network?): $names"
  archives_out
  if [ "$variant" = minbase ]; then
    check "no systemd-sysusers in the root: the fallback (groupadd, useradd) is what runs" \
      test ! -e "$root/usr/bin/systemd-sysusers"
  else
    check "systemd-sysusers and systemd-tmpfiles in the root" \
      test -x "$root/usr/bin/systemd-sysusers" -a -x "$root/usr/bin/systemd-tmpfiles"
  fi
  local before
  before=$(snapshot)

  cp "$deb" "$root/tmp/hoopd.deb"
  if out=$(in_root dpkg -i /tmp/hoopd.deb 2>&1); then
    pass "dpkg -i"
  else
    printf '%s\n' "$out" >&2
    fail "dpkg -i"
    return
  fi
  check "dpkg: hoopd installed" \
    test "$(pkg_status)" = "install ok installed"
  local f
  for f in usr/bin/hoopd usr/bin/hoopctl usr/bin/hoopsim; do
    check "/$f is executable" test -x "$root/$f"
  done
  for f in usr/lib/systemd/system/hoopd.service usr/lib/sysusers.d/hoopd.conf \
    usr/lib/tmpfiles.d/hoopd.conf usr/lib/udev/rules.d/99-crazyradio.rules \
    usr/share/hoopd/scenarios/README.md usr/share/hoopd/scenarios/paper.yaml \
    usr/share/hoopd/scenarios/suite/README.md usr/share/hoopd/scenarios/suite/throws.yaml \
    usr/share/doc/hoopd/copyright usr/share/doc/hoopd/changelog.gz; do
    check "/$f" test -f "$root/$f"
  done
  check "/etc/hoopd/hoopd.yaml is a conffile" \
    grep -qE '^ /etc/hoopd/hoopd.yaml [0-9a-f]{32}$' <<<"$(pkg_field Conffiles)"
  check "the unit runs /usr/bin/hoopd on /etc/hoopd/hoopd.yaml" \
    grep -qx 'ExecStart=/usr/bin/hoopd --config /etc/hoopd/hoopd.yaml --socket /run/hoopd/control.sock' \
    "$root/usr/lib/systemd/system/hoopd.service"

  # The user and group of lib/sysusers.d/hoopd.conf, whichever way they were made.
  local uid gid
  uid=$(field hoopd passwd 3)
  gid=$(field hoop group 3)
  check "group hoop exists, a system group" test -n "$gid" -a "${gid:-1000}" -lt 1000
  check "user hoopd exists, a system user" test -n "$uid" -a "${uid:-1000}" -lt 1000
  check "hoopd's primary group is hoop" test "$(field hoopd passwd 4)" = "${gid:-none}"
  check "hoopd's home is /var/lib/hoopd, shell /usr/sbin/nologin" \
    test "$(field hoopd passwd 6):$(field hoopd passwd 7)" = "/var/lib/hoopd:/usr/sbin/nologin"
  check "hoopd is in group plugdev" grep -qE '(:|,)hoopd(,|$)' <<<"$(grep '^plugdev:' "$root/etc/group")"
  check "/etc/hoopd is 2775 root:hoop" test "$(stat -c '%a %u:%g' "$root/etc/hoopd")" = "2775 0:$gid"
  check "/etc/hoopd/hoopd.yaml is 664 root:hoop (a statoverride)" \
    test "$(stat -c '%a %u:%g' "$root/etc/hoopd/hoopd.yaml")" = "664 0:$gid"
  check "/run/hoopd is 770 hoopd:hoop" test "$(stat -c '%a %u:%g' "$root/run/hoopd")" = "770 $uid:$gid"

  # The installed programs, with the libraries of the Depends alone.
  check "no library is missing" test -z "$(in_root ldd /usr/bin/hoopd /usr/bin/hoopctl /usr/bin/hoopsim | grep 'not found')"
  local version
  version=$(dpkg-deb -f "$deb" Version)
  out=$(in_root hoopd --version 2>&1) || true
  check "hoopd --version says $version" grep -qF "hoopd $version" <<<"$out"
  out=$(chroot --userspec=hoopd:hoop "$root" /usr/bin/hoopd --check-config /etc/hoopd/hoopd.yaml 2>&1) ||
    { printf '%s\n' "$out" >&2; fail "hoopd --check-config /etc/hoopd/hoopd.yaml, as user hoopd"; }
  check "hoopd --check-config reads the shipped config (its radio link)" \
    grep -qF 'radio://0/80/2M/E7E7E7E7E7' <<<"$out"
  out=$(in_root hoopctl --help 2>&1) || fail "hoopctl --help"
  out=$(in_root hoopsim trials --scenario /usr/share/hoopd/scenarios/paper.yaml --count 5 \
    --jobs 2 2>&1) || { printf '%s\n' "$out" >&2; fail "hoopsim trials on the installed paper.yaml"; }
  check "hoopsim trials flew 5 trials of the installed scenario" grep -qF '5 trials, seed 1' <<<"$out"

  # Installing again over an edited config: the edit stays, the scripts run twice cleanly.
  echo "# edited by the install test" >>"$root/etc/hoopd/hoopd.yaml"
  if out=$(in_root dpkg -i /tmp/hoopd.deb 2>&1); then pass "dpkg -i again"; else
    printf '%s\n' "$out" >&2
    fail "dpkg -i again"
  fi
  check "the edited conffile survives a reinstall" grep -qx '# edited by the install test' "$root/etc/hoopd/hoopd.yaml"
  check "one user hoopd, one group hoop" \
    test "$(grep -c '^hoopd:' "$root/etc/passwd"):$(grep -c '^hoop:' "$root/etc/group")" = "1:1"

  # What the service would leave: trial logs, and (with systemd) the link `systemctl enable`
  # makes.
  install -d -o "$uid" -g "$gid" -m 0750 "$root/var/lib/hoopd/trials"
  echo "t,x" >"$root/var/lib/hoopd/trials/trial_0001.csv"
  if [ "$variant" = systemd ]; then
    in_root systemctl enable hoopd.service >/dev/null 2>&1 || fail "systemctl enable hoopd"
    check "systemctl enable made its link" \
      test -L "$root/etc/systemd/system/multi-user.target.wants/hoopd.service"
  fi

  if out=$(in_root dpkg -r hoopd 2>&1); then pass "dpkg -r"; else
    printf '%s\n' "$out" >&2
    fail "dpkg -r"
  fi
  check "after remove: dpkg keeps only the config" \
    test "$(pkg_status)" = "deinstall ok config-files"
  for f in usr/bin/hoopd usr/bin/hoopctl usr/bin/hoopsim usr/lib/systemd/system/hoopd.service \
    usr/lib/udev/rules.d/99-crazyradio.rules usr/share/hoopd; do
    check "after remove: /$f is gone" test ! -e "$root/$f"
  done
  check "after remove: the conffile stays" test -f "$root/etc/hoopd/hoopd.yaml"
  check "after remove: the trial logs stay" test -f "$root/var/lib/hoopd/trials/trial_0001.csv"

  if out=$(in_root dpkg -P hoopd 2>&1); then pass "dpkg -P"; else
    printf '%s\n' "$out" >&2
    fail "dpkg -P"
  fi
  check "after purge: dpkg knows no hoopd" test -z "$(pkg_status)"
  for f in etc/hoopd var/lib/hoopd run/hoopd etc/systemd/system/multi-user.target.wants/hoopd.service; do
    check "after purge: /$f is gone" test ! -e "$root/$f" -a ! -L "$root/$f"
  done
  check "after purge: no statoverride left" test -z "$(in_root dpkg-statoverride --list | grep hoopd || true)"
  check "after purge: user hoopd and group hoop are kept (docs/packaging.md)" \
    test -n "$(field hoopd passwd 3)" -a -n "$(field hoop group 3)"
  # Nothing else: the root's paths as before the install, but for the files the user and
  # group tools rewrite with a backup, and the directories systemctl enable made.
  local after extra missing allowed='^\./etc/(passwd|group|shadow|gshadow)-$|^\./etc/systemd/system/multi-user\.target\.wants$'
  after=$(snapshot)
  extra=$(comm -13 <(printf '%s\n' "$before") <(printf '%s\n' "$after") | grep -Ev "$allowed" || true)
  missing=$(comm -23 <(printf '%s\n' "$before") <(printf '%s\n' "$after") || true)
  if [ -z "$extra" ]; then pass "after purge: nothing new left in the root"; else
    fail "after purge, left behind: $(tr '\n' ' ' <<<"$extra")"
  fi
  if [ -z "$missing" ]; then pass "after purge: nothing of the root's own removed"; else
    fail "after purge, removed: $(tr '\n' ' ' <<<"$missing")"
  fi
  say "$variant: $((SECONDS - start)) s"
}

total_start=$SECONDS
make_minbase
for variant in "${variants[@]}"; do
  [ "$variant" = systemd ] && make_systemd
done
for variant in "${variants[@]}"; do
  run_variant
  cleanup
done
variant=all
say "$(basename "$deb") in ${variants[*]}: $failures failed checks, $((SECONDS - total_start)) s"
[ "$failures" -eq 0 ]

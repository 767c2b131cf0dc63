#!/usr/bin/env bash
# Checks of the files in systemd/, one mode per ctest:
#   settings DIR          hoopd.service keeps what real-time flight needs (no tool needed)
#   verify DIR WORK HOOPD systemd-analyze verify on the unit, ExecStart pointed at HOOPD
#   sysusers DIR WORK CONFIG_DIR
#                         systemd-sysusers and systemd-tmpfiles apply the snippets to WORK/root;
#                         CONFIG_DIR (/etc/hoopd under the prefix /usr) must come out 2775 root:hoop
#   udev DIR              the Crazyradio rule covers both USB IDs (udevadm verify when present)
# Exit 0 pass, 1 fail, 77 skip (the tool is not installed), 2 bad usage.
set -u

mode=${1:-}
dir=${2:-}
if [ -z "$mode" ] || [ ! -d "$dir" ]; then
  echo "usage: $0 MODE SYSTEMD_DIR [WORK_DIR] [HOOPD or CONFIG_DIR]" >&2
  exit 2
fi
unit=$dir/hoopd.service
status=0
fail() {
  echo "FAIL: $*"
  status=1
}

# Effective values of a [Service] key, one per line: comments dropped, repeated keys kept in
# order (systemd accumulates list settings such as AmbientCapabilities=).
values() {
  awk -v key="$1" '
    /^[[:space:]]*\[/ { section = $0; gsub(/[[:space:]\[\]]/, "", section); next }
    /^[[:space:]]*[#;]/ || section != "Service" { next }
    {
      eq = index($0, "=")
      if (eq == 0) next
      k = substr($0, 1, eq - 1); v = substr($0, eq + 1)
      gsub(/^[[:space:]]+|[[:space:]]+$/, "", k); gsub(/^[[:space:]]+|[[:space:]]+$/, "", v)
      if (k == key) print v
    }' "$unit"
}
# The last assignment wins for single-valued keys.
value() { values "$1" | tail -n 1; }

check_settings() {
  [ "$(value Type)" = notify ] || fail "Type= must be notify (is '$(value Type)')"
  [ "$(value NotifyAccess)" = main ] || fail "NotifyAccess= must be main"
  local watchdog
  watchdog=$(value WatchdogSec)
  case $watchdog in
    '' | 0 | 0s | infinity) fail "WatchdogSec= must be set to a finite, non-zero time (is '$watchdog')" ;;
  esac
  local rtprio
  rtprio=$(value LimitRTPRIO)
  if ! [[ $rtprio =~ ^[0-9]+$ ]] || [ "$rtprio" -lt 80 ] || [ "$rtprio" -gt 99 ]; then
    fail "LimitRTPRIO= must cover the config's priorities (80 at most), is '$rtprio'"
  fi
  [ "$(value LimitMEMLOCK)" = infinity ] || fail "LimitMEMLOCK= must be infinity for mlockall"
  local ambient bounding cap
  ambient=" $(values AmbientCapabilities | tr '\n' ' ') "
  bounding=" $(values CapabilityBoundingSet | tr '\n' ' ') "
  for cap in CAP_SYS_NICE CAP_IPC_LOCK; do
    [[ $ambient == *" $cap "* ]] || fail "AmbientCapabilities= lacks $cap"
    [[ $bounding == *" $cap "* && $bounding != *"~"* ]] || fail "CapabilityBoundingSet= lacks $cap"
  done
  case $(value RestrictRealtime | tr '[:upper:]' '[:lower:]') in
    yes | true | on | 1) fail "RestrictRealtime= would forbid SCHED_FIFO" ;;
  esac
  local key
  for key in CPUSchedulingPolicy CPUSchedulingPriority CPUAffinity; do
    [ -z "$(value $key)" ] || fail "$key= overrides the config's per-thread scheduling"
  done
  [ "$(value PrivateDevices)" != yes ] || fail "PrivateDevices=yes hides the Crazyradio"
  [[ " $(values DeviceAllow | tr '\n' ' ') " == *"char-usb_device"* ]] ||
    fail "DeviceAllow= lacks char-usb_device"
  [[ $(value ExecStart) == *hoopd*--config* ]] || fail "ExecStart= does not run hoopd --config"
  [ $status -eq 0 ] && echo "hoopd.service: Type=notify, WatchdogSec=$watchdog, LimitRTPRIO=$rtprio," \
    "LimitMEMLOCK=infinity, CAP_SYS_NICE CAP_IPC_LOCK, no RestrictRealtime"
}

check_verify() {
  local work=${3:?work directory} hoopd=${4:?path to the built hoopd}
  command -v systemd-analyze > /dev/null || { echo "systemd-analyze not installed: skipped"; exit 77; }
  [ -x "$hoopd" ] || { fail "$hoopd is not built"; return; }
  # ExecStart= takes only absolute paths.
  hoopd=$(cd "$(dirname "$hoopd")" && pwd)/$(basename "$hoopd")
  rm -rf "$work" && mkdir -p "$work" || exit 2
  # verify insists that ExecStart's binary exist; the installed path does not here, so the
  # copy runs the one just built, the rest of the line unchanged.
  sed -E "s#^(ExecStart=[-@:+!]*)[^[:space:]]+#\1${hoopd}#" "$unit" > "$work/hoopd.service"
  grep -q "^ExecStart=${hoopd} " "$work/hoopd.service" || { fail "could not rewrite ExecStart="; return; }
  local out rc ours
  out=$(systemd-analyze verify --man=no "$work/hoopd.service" 2>&1)
  rc=$?
  [ -n "$out" ] && printf '%s\n' "$out"
  # The host may have complaints of its own (other units, a missing /run/systemd in a
  # container); only ours fail the test.
  ours=$(printf '%s\n' "$out" | grep -F hoopd.service || true)
  [ -z "$ours" ] || fail "systemd-analyze verify warns about hoopd.service"
  [ $rc -eq 0 ] || [ -n "$ours" ] || echo "note: systemd-analyze exited $rc, about other units only"
  # The exposure score, for the record; not a pass/fail criterion.
  systemd-analyze security --offline=yes --no-pager "$work/hoopd.service" 2>/dev/null |
    grep -F 'Overall exposure' || true
  [ $status -eq 0 ] && echo "systemd-analyze verify: no warnings about hoopd.service"
}

check_sysusers() {
  local work=${3:?work directory} config_dir=${4:?the config directory tmpfiles creates}
  if ! command -v systemd-sysusers > /dev/null || ! command -v systemd-tmpfiles > /dev/null; then
    echo "systemd-sysusers or systemd-tmpfiles not installed: skipped"
    exit 77
  fi
  local root=$work/root out
  rm -rf "$work" && mkdir -p "$root/etc" || exit 2
  # Both tools resolve files under --root when the path is relative, so give absolute ones.
  local sysusers tmpfiles
  sysusers=$(cd "$dir" && pwd)/hoopd.sysusers
  tmpfiles=$(cd "$dir" && pwd)/hoopd.tmpfiles

  out=$(systemd-sysusers --root="$root" "$sysusers" 2>&1) || fail "systemd-sysusers failed"
  [ -n "$out" ] && printf '%s\n' "$out"
  printf '%s\n' "$out" | grep -qF hoopd.sysusers && fail "systemd-sysusers warns about hoopd.sysusers"
  local hoop_gid user_gid plugdev
  hoop_gid=$(awk -F: '$1 == "hoop" { print $3 }' "$root/etc/group" 2>/dev/null)
  user_gid=$(awk -F: '$1 == "hoopd" { print $4 }' "$root/etc/passwd" 2>/dev/null)
  plugdev=$(awk -F: '$1 == "plugdev" { print $4 }' "$root/etc/group" 2>/dev/null)
  [ -n "$hoop_gid" ] || fail "no group hoop"
  { [ -z "$user_gid" ] || [ "$user_gid" != "$hoop_gid" ]; } && fail "hoopd's primary group is not hoop"
  [[ ,$plugdev, == *,hoopd,* ]] || fail "hoopd is not a member of plugdev"

  out=$(systemd-tmpfiles --root="$root" --create "$tmpfiles" 2>&1)
  local rc=$?
  [ -n "$out" ] && printf '%s\n' "$out"
  # Syntax errors name the file and line; those fail everywhere.
  printf '%s\n' "$out" | grep -qF hoopd.tmpfiles && fail "systemd-tmpfiles warns about hoopd.tmpfiles"
  if [ "$(id -u)" -eq 0 ]; then
    [ $rc -eq 0 ] || fail "systemd-tmpfiles --create failed"
    local hoopd_uid got
    hoopd_uid=$(awk -F: '$1 == "hoopd" { print $3 }' "$root/etc/passwd" 2>/dev/null)
    got=$(stat -c '%a %u:%g' "$root/run/hoopd" 2>&1)
    [ "$got" = "770 $hoopd_uid:$hoop_gid" ] || fail "/run/hoopd is '$got', want 770 hoopd:hoop"
    got=$(stat -c '%a %u:%g' "$root$config_dir" 2>&1)
    [ "$got" = "2775 0:$hoop_gid" ] || fail "$config_dir is '$got', want 2775 root:hoop"
  else
    echo "not root: ownership of the created directories not checked"
  fi
  [ $status -eq 0 ] && echo "sysusers: hoopd in hoop and plugdev; tmpfiles: /run/hoopd, $config_dir"
}

check_udev() {
  local rules=$dir/99-crazyradio.rules id
  [ -f "$rules" ] || { fail "no $rules"; return; }
  for id in 7777 0101; do
    grep -E '^[^#]*ATTRS?\{idVendor\}=="1915"' "$rules" | grep -E "ATTRS?\{idProduct\}==\"$id\"" |
      grep -qE 'GROUP="(plugdev|hoop)"' || fail "no rule giving a group access to 1915:$id"
  done
  # udevadm verify arrived in systemd 253; Debian 12 has 252.
  if command -v udevadm > /dev/null && udevadm verify --help > /dev/null 2>&1; then
    udevadm verify "$rules" || fail "udevadm verify"
  fi
  [ $status -eq 0 ] && echo "99-crazyradio.rules: 1915:7777 and 1915:0101"
}

case $mode in
  settings) check_settings ;;
  verify) check_verify "$@" ;;
  sysusers) check_sysusers "$@" ;;
  udev) check_udev ;;
  *) echo "unknown mode $mode" >&2; exit 2 ;;
esac
exit $status

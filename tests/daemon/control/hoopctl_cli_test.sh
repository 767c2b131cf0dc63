#!/usr/bin/env bash
# The shipped hoopctl binary end to end: help, exit statuses and answers, against nothing, a
# directory it cannot enter, and a fake daemon (hoopctl_fake_daemon) on a real socket.
# usage: hoopctl_cli_test.sh CASE HOOPCTL FAKE_DAEMON. Exit 77 means skipped.
set -u
case_name=${1:?case} hoopctl=${2:?hoopctl} fake=${3:?fake daemon}
work=$(mktemp -d /tmp/hoopctl-cli-XXXXXX) || exit 1
daemon_pid=
cleanup() {
  [ -n "$daemon_pid" ] && kill "$daemon_pid" 2>/dev/null && wait "$daemon_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
failures=0

# expect STATUS REGEX CMD...: runs CMD, checks its exit status and that its output matches.
expect() {
  local want=$1 pattern=$2 out status
  shift 2
  out=$("$@" 2>&1)
  status=$?
  if [ "$status" -ne "$want" ] || ! grep -Eq -- "$pattern" <<<"$out"; then
    echo "FAIL: $* -> exit $status (want $want), output:"
    echo "$out" | sed 's/^/    /'
    echo "  expected to match: $pattern"
    failures=$((failures + 1))
  else
    echo "ok: $* -> $status"
  fi
}

# as_nobody CMD...: runs CMD as uid/gid 65534 without supplementary groups (needs root).
as_nobody() {
  cp "$hoopctl" "$work/hoopctl" && chmod 755 "$work" "$work/hoopctl"
  setpriv --reuid=65534 --regid=65534 --clear-groups "$@"
}

start_daemon() {
  "$fake" "$work/d.sock" 2>"$work/daemon.log" &
  daemon_pid=$!
  for _ in $(seq 100); do
    [ -S "$work/d.sock" ] && return 0
    sleep 0.05
  done
  echo "FAIL: the fake daemon did not start"; cat "$work/daemon.log"; exit 1
}

case $case_name in
  help)
    out=$("$hoopctl" --help) || { echo "FAIL: --help exits $?"; exit 1; }
    for word in status arm disarm takeoff trigger land kill stats trial --socket --json \
                --timeout "Exit status" /run/hoopd/control.sock; do
      grep -q -- "$word" <<<"$out" || { echo "FAIL: --help does not mention $word"; failures=1; }
    done
    expect 0 "--watch.*--interval" "$hoopctl" status --help
    ;;
  usage)
    expect 2 "A subcommand is required" "$hoopctl"
    expect 2 "^hoopctl: unknown command 'fly'; commands: status, arm, disarm, takeoff, trigger, land, kill, stats, trial$" \
      "$hoopctl" fly
    expect 2 "--interval requires --watch" "$hoopctl" status --interval 1
    expect 2 "timeout" "$hoopctl" --timeout -1 status
    ;;
  not_running)
    expect 3 "^hoopctl: hoopd is not running \(no socket at /nonexistent/x.sock\)$" \
      "$hoopctl" --socket /nonexistent/x.sock status
    python3 -c 'import socket,sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' \
      "$work/stale.sock" 2>/dev/null &&
      expect 3 "hoopd is not running \(nothing listens on $work/stale.sock\)" \
        "$hoopctl" --socket "$work/stale.sock" arm
    ;;
  permission)
    mkdir -m 700 "$work/locked"
    if [ "$(id -u)" -eq 0 ]; then
      command -v setpriv >/dev/null || exit 77
      as_nobody "$work/hoopctl" --socket "$work/locked/x.sock" status >"$work/out" 2>&1
      status=$?
      out=$(cat "$work/out")
    else
      chmod 000 "$work/locked"
      out=$("$hoopctl" --socket "$work/locked/x.sock" status 2>&1)
      status=$?
    fi
    if [ "$status" -ne 4 ] || ! grep -q "permission denied on $work/locked/x.sock: join group hoop" <<<"$out"; then
      echo "FAIL: unreachable socket -> exit $status: $out"; failures=1
    else
      echo "ok: unreachable socket -> 4: $out"
    fi
    ;;
  daemon)
    start_daemon
    s=(--socket "$work/d.sock")
    expect 0 "^armed$" "$hoopctl" "${s[@]}" arm
    expect 1 "^refused: trigger is refused in TakingOff: it is accepted only in Hovering$" \
      "$hoopctl" "${s[@]}" trigger
    expect 1 "^refused: internal error: the landing planner fell over$" "$hoopctl" "${s[@]}" land
    expect 0 "^motors stopped$" "$hoopctl" "${s[@]}" kill
    expect 0 "^hoopd +Hovering +up 12.3 s" "$hoopctl" "${s[@]}" status
    expect 0 "quad +tracked +3.1 ms old +at \(0.50, -1.00, 1.25\) m" "$hoopctl" "${s[@]}" status
    expect 0 '^\{"v":1,"id":1,"ok":true,"state":"Armed","message":"armed"\}$' \
      "$hoopctl" "${s[@]}" --json arm
    expect 1 '^\{"v":1,"id":1,"ok":false,.*"error":"trigger is refused' \
      "$hoopctl" "${s[@]}" trigger --json
    expect 0 "control +10 ms +1234 +0 +2/5/9" "$hoopctl" "${s[@]}" stats
    expect 0 "^no trial flown yet$" "$hoopctl" "${s[@]}" trial
    # --watch: frames until Ctrl-C (exit 0) ...
    # (Ctrl-C only once it has drawn frames: a loaded machine can take longer than any fixed
    # delay to start it, and a SIGINT before its handler is in place would be lost.)
    "$hoopctl" "${s[@]}" status --watch --interval 0.2 >"$work/watch" 2>&1 &
    watch_pid=$!
    for _ in $(seq 1 300); do
      [ "$(grep -c "^hoopd " "$work/watch")" -ge 3 ] && break
      sleep 0.1
    done
    kill -INT "$watch_pid"
    status=0
    wait "$watch_pid" || status=$?
    frames=$(grep -c "^hoopd " "$work/watch")
    if [ "$status" -ne 0 ] || [ "$frames" -lt 3 ]; then
      echo "FAIL: status --watch -> exit $status, $frames frames"; failures=$((failures + 1))
    else
      echo "ok: status --watch -> 0 after $frames frames"
    fi
    if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null; then
      chmod 755 "$work"  # the socket itself (0660, root's group) is what keeps nobody out
      expect 4 "permission denied on $work/d.sock: join group hoop" \
        as_nobody "$work/hoopctl" "${s[@]}" status
    fi
    # ... or until the daemon goes away (exit 3).
    "$hoopctl" "${s[@]}" status --watch --interval 0.1 >"$work/watch2" 2>&1 &
    watch_pid=$!
    sleep 0.5
    kill "$daemon_pid"; wait "$daemon_pid"; daemon_pid=
    wait "$watch_pid"
    status=$?
    if [ "$status" -ne 3 ] || ! grep -q "hoopd is not running" "$work/watch2"; then
      echo "FAIL: status --watch when the daemon stops -> exit $status"; tail -3 "$work/watch2"
      failures=$((failures + 1))
    else
      echo "ok: status --watch when the daemon stops -> 3"
    fi
    [ -e "$work/d.sock" ] && { echo "FAIL: the daemon left its socket behind"; failures=$((failures + 1)); }
    expect 3 "hoopd is not running \(no socket at $work/d.sock\)" "$hoopctl" "${s[@]}" status
    grep -q "control: arm from pid [0-9]* uid $(id -u) gid $(id -g): accepted (Armed)" \
      "$work/daemon.log" || { echo "FAIL: the daemon did not log the arm"; failures=$((failures + 1)); }
    ;;
  *)
    echo "unknown case $case_name"; exit 2 ;;
esac
[ "$failures" -eq 0 ]

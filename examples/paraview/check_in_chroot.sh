#!/bin/bash
# Render the standard ParaView views of tidesurf run folders with Debian's real pvpython, in a
# separate Debian root, so that the build machine keeps libvtk9-dev (Debian's paraview and
# python3-paraview conflict with it). A check step, not a build dependency: scripts/setup does
# not run it.
#
#   sudo examples/paraview/check_in_chroot.sh RUN_DIR [RUN_DIR ...] PNG_DIR
#
# For each RUN_DIR, open_run.py writes its views to PNG_DIR/<run folder name>/, and
# show_surface.py and show_particles.py render one map and one particle series
# (PNG_DIR/<name>/show_*.png). The run folders are bind-mounted read-only; only PNG_DIR is written.
#
# Environment: CHROOT (default /work/chroot-pv), made with debootstrap when it lacks pvpython;
# MIRROR (default: the first Debian URI of this host's apt sources); SUITE (default bookworm);
# CPU (default 1: the CPU the check is pinned to, at nice 10, to leave the others alone).
# Offscreen route: `pvpython --force-offscreen-rendering` first; if it fails, `xvfb-run -a pvpython`
# (with Xvfb's -noreset, see below).
set -euo pipefail

if [ $# -lt 2 ]; then
  sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
[ "$(id -u)" = 0 ] || { echo "check_in_chroot.sh: needs root (debootstrap, chroot, mount)" >&2; exit 2; }

here=$(cd "$(dirname "$0")" && pwd)
png_dir=${*: -1}
runs=("${@:1:$#-1}")
chroot_dir=${CHROOT:-/work/chroot-pv}
suite=${SUITE:-bookworm}
cpu=${CPU:-1}
for run in "${runs[@]}"; do
  [ -d "$run" ] || { echo "check_in_chroot.sh: not a run folder: $run" >&2; exit 2; }
  appended=$( (grep -l -s '<AppendedData' -r --include='*.vtp' "$run" || true) | wc -l)
  if [ "$appended" -gt 0 ]; then  # written by a tidesurf build from before the inline layout
    echo "check_in_chroot.sh: $run has $appended .vtp file(s) with an <AppendedData> section, which" >&2
    echo "  ParaView 5.11 cannot read with bookworm's expat (examples/README.md); rewrite a copy with" >&2
    echo "  python3 examples/paraview/inline_vtp.py COPY" >&2
    exit 2
  fi
done
mkdir -p "$png_dir"
png_dir=$(cd "$png_dir" && pwd)
slow() { nice -n 10 taskset -c "$cpu" "$@"; }

# The mirror this host's apt already uses (deb822 .sources or one-line .list files).
host_mirror() {
  local uri
  uri=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | awk '{print $2}' | grep -v security | head -n1 || true)
  [ -n "$uri" ] || uri=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list |
                         awk '{print $2}' | grep -v security | head -n1 || true)
  echo "$uri"
}

mounted=()
cleanup() {
  local k
  for ((k = ${#mounted[@]} - 1; k >= 0; k--)); do umount "${mounted[k]}" 2>/dev/null || umount -l "${mounted[k]}" || true; done
}
trap cleanup EXIT
bind() {  # bind SRC DST [ro]
  mkdir -p "$2"
  mount --bind "$1" "$2"
  mounted+=("$2")
  if [ "${3:-}" = ro ]; then mount -o remount,bind,ro "$2"; fi
}

if [ ! -x "$chroot_dir/usr/bin/pvpython" ]; then
  if [ ! -x "$chroot_dir/bin/sh" ]; then
    command -v debootstrap >/dev/null || slow apt-get install -y debootstrap
    mirror=${MIRROR:-$(host_mirror)}
    [ -n "$mirror" ] || { echo "check_in_chroot.sh: no Debian mirror in /etc/apt; set MIRROR" >&2; exit 2; }
    echo "== debootstrap $suite into $chroot_dir from $mirror"
    slow debootstrap --variant=minbase "$suite" "$chroot_dir" "$mirror"
  fi
  cp /etc/resolv.conf "$chroot_dir/etc/resolv.conf"
  bind /proc "$chroot_dir/proc"
  bind /dev "$chroot_dir/dev"
  bind /dev/pts "$chroot_dir/dev/pts"
  echo "== apt-get install paraview xvfb in $chroot_dir"
  slow chroot "$chroot_dir" apt-get update
  DEBIAN_FRONTEND=noninteractive slow chroot "$chroot_dir" apt-get install -y --no-install-recommends \
    paraview python3-paraview xvfb xauth
  cleanup
  mounted=()
fi

bind /proc "$chroot_dir/proc"
bind /dev "$chroot_dir/dev"
bind /sys "$chroot_dir/sys" ro  # hwloc (under ParaView's MPI) reads the CPU topology there
bind "$here" "$chroot_dir/mnt/tidesurf/scripts" ro
bind "$png_dir" "$chroot_dir/mnt/tidesurf/png"
echo "== $(chroot "$chroot_dir" pvpython --version 2>&1 | tail -n1)"

# pvpython inside the root, with the offscreen route that works: a probe renders one view with
# --force-offscreen-rendering (Debian's 5.11 opens even that window through X: it crashes without a display),
# else under xvfb-run. -noreset: Xvfb otherwise resets when its first client (hwloc's probe of
# the display, under ParaView's MPI) disconnects, and VTK's connection a moment later fails
# ("bad X server connection").
cat > "$chroot_dir/tmp/tidesurf_probe.py" <<'PY'
from paraview.simple import CreateView, Render, Show, Sphere
view = CreateView("RenderView")
Show(Sphere(), view)
Render(view)
print("probe rendered")
PY
route=(pvpython --force-offscreen-rendering)
if ! slow chroot "$chroot_dir" env -u DISPLAY HOME=/tmp "${route[@]}" /tmp/tidesurf_probe.py \
     > "$png_dir/offscreen_probe.log" 2>&1; then
  echo "== pvpython --force-offscreen-rendering failed (log: $png_dir/offscreen_probe.log); using xvfb-run"
  route=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython)
  slow chroot "$chroot_dir" env HOME=/tmp "${route[@]}" /tmp/tidesurf_probe.py ||
    { echo "check_in_chroot.sh: pvpython renders neither offscreen nor under xvfb-run" >&2; exit 1; }
fi
echo "== offscreen route: ${route[*]}"
pv() { slow chroot "$chroot_dir" env HOME=/tmp "${route[@]}" "$@" 2>&1 | { grep -v "^\[hwloc/linux\]" || true; }; }

status=0
k=0
for run in "${runs[@]}"; do
  name=$(basename "$(cd "$run" && pwd)")
  inside=/mnt/tidesurf/run$k
  bind "$(cd "$run" && pwd)" "$chroot_dir$inside" ro
  mkdir -p "$png_dir/$name"
  out=/mnt/tidesurf/png/$name
  echo "== open_run.py $run -> $png_dir/$name"
  start=$(date +%s)
  pv /mnt/tidesurf/scripts/open_run.py "$inside" "$out" || { echo "FAIL: open_run.py on $run"; status=1; }
  echo "   open_run.py took $(( $(date +%s) - start )) s (${route[*]})"
  # The two single-view scripts, on the first surface map and particle series open_run.py found.
  surface=$(cd "$run" && find . -name surface.vtp -path './*/*' | sort | head -n1)
  [ -n "$surface" ] || surface=$(cd "$run" && find . -name surface.vtp | sort | head -n1)
  if [ -n "$surface" ]; then
    pv /mnt/tidesurf/scripts/show_surface.py "$inside/${surface#./}" max_slope_change_deg "$out/show_surface.png" ||
      { echo "FAIL: show_surface.py on $run/$surface"; status=1; }
  fi
  particles=$(cd "$run" && find . -name particles.pvd | sort | head -n1)
  if [ -n "$particles" ]; then
    pv /mnt/tidesurf/scripts/show_particles.py "$inside/${particles#./}" "$out/show_particles.png" ||
      { echo "FAIL: show_particles.py on $run/$particles"; status=1; }
  fi
  ls -l "$png_dir/$name"
  k=$((k + 1))
done
exit $status

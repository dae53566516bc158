#!/usr/bin/env bash
# Whole-process benchmarks of `raytree render`: the classic scene beside POV-Ray (when
# `povray` is installed) and tinyraytracer (when TINYRAYTRACER names its source), the
# growth of render time with the object count, and meshes of up to a million triangles.
# Usage: scripts/bench.sh [runs]   (each figure is the best of `runs`, default 3)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

cargo build --release --quiet
bin=target/release/raytree

# Best wall time, CPU time (user + sys) and peak memory of a command, over $runs runs.
measure() {
  local best_wall=999999 best_cpu=0 best_mem=0
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "%e %U %S %M" -o "$out/time" "$@" >/dev/null 2>"$out/stderr"
    read -r wall user sys mem < "$out/time"
    if awk "BEGIN{exit !($wall < $best_wall)}"; then
      best_wall=$wall best_cpu=$(awk "BEGIN{print $user + $sys}") best_mem=$mem
    fi
  done
  echo "$best_wall $best_cpu $best_mem"
}

# `measure` of a command run alternately with the classic scene, and the classic scene's
# best wall time of those runs: a ratio of runs made side by side, as the machine's speed
# drifts within a run.
measure_beside_classic() {
  local best="999999 0 0" classic=999999 line c
  for _ in $(seq "$runs"); do
    c=$(runs=1 measure "$bin" render benches/scenes/classic.toml -o "$out/classic.png")
    line=$(runs=1 measure "$@")
    if awk "BEGIN{exit !(${c%% *} < $classic)}"; then classic=${c%% *}; fi
    if awk "BEGIN{exit !(${line%% *} < ${best%% *})}"; then best=$line; fi
  done
  echo "$best $classic"
}

# The rays the render says it traced.
rays() { grep -o '[0-9]* rays (' "$out/stderr" | grep -o '[0-9]*' || echo 0; }

echo "machine: $(nproc) cores, $(uname -m); raytree $(git rev-parse --short HEAD 2>/dev/null || echo '?')"
echo
echo "## The classic scene, 1920x1080, whole process, PNG written (best of $runs)"
read -r wall cpu mem < <(measure "$bin" render benches/scenes/classic.toml -o "$out/classic.png")
classic_wall=$wall
printf "%-10s %8s s wall %8s s cpu %8s KB peak %12s rays %8.2f M rays/s\n" raytree "$wall" "$cpu" "$mem" "$(rays)" "$(awk "BEGIN{print $(rays) / $wall / 1e6}")"
if command -v povray >/dev/null; then
  read -r pwall pcpu pmem < <(measure povray +Ibenches/scenes/classic.pov +O"$out/pov.png" +W1920 +H1080 -A +WT2 -D +FN -GA File_Gamma=1.0)
  printf "%-10s %8s s wall %8s s cpu %8s KB peak\n" povray "$pwall" "$pcpu" "$pmem"
  printf "raytree / povray: %.2f of the wall time, %.2f of the cpu time\n" \
    "$(awk "BEGIN{print $wall / $pwall}")" "$(awk "BEGIN{print $cpu / $pcpu}")"
else
  echo "povray: not installed (apt-get install povray) - no comparison"
fi
# tinyraytracer draws the same scene; TINYRAYTRACER names its source file
# (tinyraytracer.cpp of github.com/ssloy/tinyraytracer), built here at 1920x1080.
if [ -n "${TINYRAYTRACER:-}" ] && [ -f "$TINYRAYTRACER" ] && command -v g++ >/dev/null; then
  sed -e 's/width  = 1024;/width  = 1920;/' -e 's/height = 768;/height = 1080;/' \
    "$TINYRAYTRACER" > "$out/tiny.cpp"
  g++ -O3 -fopenmp -o "$out/tiny" "$out/tiny.cpp"
  read -r twall tcpu tmem < <(cd "$out" && OMP_NUM_THREADS=$(nproc) measure ./tiny)
  printf "%-10s %8s s wall %8s s cpu %8s KB peak\n" tinyraytracer "$twall" "$tcpu" "$tmem"
  printf "raytree / tinyraytracer: %.2f of the wall time\n" "$(awk "BEGIN{print $wall / $twall}")"
else
  echo "tinyraytracer: set TINYRAYTRACER to its tinyraytracer.cpp (and install g++) to compare"
fi

echo
echo "## The classic scene with anti-aliasing and a distributed light, 1920x1080 (best of $runs)"
printf "%-34s %8s %8s %12s %10s\n" setting wall cpu rays "x 1 ray"
aa() {
  local label=$1; shift
  read -r wall cpu mem < <(measure "$bin" render benches/scenes/classic.toml -o "$out/aa.png" "$@")
  printf "%-34s %8s %8s %12s %10.2f\n" "$label" "$wall" "$cpu" "$(rays)" "$(awk "BEGIN{print $wall / $classic_wall}")"
}
aa "one ray a pixel" 
aa "grid 4x4 (--samples 4)" --samples 4
aa "adaptive, threshold 0.1, 2 levels" --set 'render.antialias.mode="adaptive"'
# The first light becomes a 4x4-sampled rect light of the same place and colour.
aa "16-sample rect light (light 1)" --set 'lights.0.shape="rect"' --set 'lights.0.edge_u=[2,0,0]' --set 'lights.0.edge_v=[0,0,2]' --set lights.0.samples=4

echo
echo "## Random spheres on a floor (scripts/gen-spheres.py), 1920x1080 (x classic: against the classic scene rendered alternately with each)"
mkdir -p benches/scenes/generated
printf "%8s %8s %8s %10s %12s %10s %14s\n" objects wall cpu "peak KB" rays "M rays/s" "x classic"
for n in 1 10 100 1000 10000 100000; do
  scene=benches/scenes/generated/spheres-$n.toml
  [ -f "$scene" ] || python3 scripts/gen-spheres.py "$n" > "$scene"
  read -r wall cpu mem classic < <(measure_beside_classic "$bin" render "$scene" -o "$out/spheres.png")
  printf "%8s %8s %8s %10s %12s %10.2f %14.2f\n" "$n" "$wall" "$cpu" "$mem" "$(rays)" \
    "$(awk "BEGIN{print $(rays) / $wall / 1e6}")" "$(awk "BEGIN{print $wall / $classic}")"
done

echo
echo "## A terrain mesh (scripts/gen-mesh.py), 1920x1080: load and hierarchy (check), then render"
printf "%10s %8s %10s %8s %10s\n" triangles "load s" "load KB" "render s" "render KB"
for n in 22 71 224 708; do
  mesh=benches/scenes/generated/terrain-$n.obj scene=benches/scenes/generated/terrain-$n.toml
  [ -f "$mesh" ] || python3 scripts/gen-mesh.py "$n" "$mesh"
  sed "s/terrain-1m.obj/terrain-$n.obj/" benches/scenes/terrain.toml > "$scene"
  read -r lwall _ lmem < <(measure "$bin" check "$scene")
  read -r rwall _ rmem < <(measure "$bin" render "$scene" -o "$out/terrain.png")
  printf "%10s %8s %10s %8s %10s\n" $((2 * n * n)) "$lwall" "$lmem" "$rwall" "$rmem"
done
echo "(the preview panel of the inspector on the largest: RAYTREE_BENCH_MESH=$scene cargo bench --bench hot -- mesh_preview)"

if command -v tmux >/dev/null; then
  echo
  echo "## The inspector's first frame (tmux, 120x40, lesson 20)"
  best=999999
  for run in $(seq "$runs"); do
    # A server of its own each run: a new one on the socket of a server still exiting
    # can fail ("server exited unexpectedly").
    socket="raytree-bench-$$-$run"
    start=$(date +%s%N)
    tmux -L "$socket" -f /dev/null new-session -d -x 120 -y 40 "$bin lesson 20"
    until tmux -L "$socket" capture-pane -p 2>/dev/null | grep -q "Ray tree of pixel"; do sleep 0.002; done
    ms=$(( ($(date +%s%N) - start) / 1000000 ))
    tmux -L "$socket" kill-server
    [ "$ms" -lt "$best" ] && best=$ms
  done
  echo "first frame after ${best} ms (includes starting tmux; polled every 2 ms)"
fi

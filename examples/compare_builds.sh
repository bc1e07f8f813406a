#!/usr/bin/env bash
# Bit-for-bit comparison of two source trees of this model:
#
#   examples/compare_builds.sh OTHER_TREE [THIS_TREE]
#
# builds `native_run` in both (one after the other, each with its own target
# directory), runs every scenario below with `--full` (every output at
# round-trip precision, each advance's report and a hash of the saved state
# at every communication point) and diffs the two. Both trees need the same
# examples/native_run.rs options. Exit status 0 when every scenario gives
# identical bytes.
set -euo pipefail
other=$(cd "$1" && pwd)
this=$(cd "${2:-$(dirname "${BASH_SOURCE[0]}")/..}" && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

SEED002="planet.J2=0 planet.mu=3.98e14 planet.radius=6.371e6 orbit.altitude=450e3 tether.length=200e3 tether.segments=20 endA.mass=10000 endB.mass=10000 init.equilibriumStretch=false solver.relTol=1e-9"
KEVLAR="tether.linearDensity=0.1 tether.EA=1e8 tether.damping=2e5"
STEEL="tether.linearDensity=0.04 tether.EA=2e8 tether.damping=2e4"
scenarios=(
  "default|"
  "seed002_kevlar_implicit|$SEED002 $KEVLAR solver.method=1 --stop 5000 --dt 1"
  "seed002_steel_implicit|$SEED002 $STEEL solver.method=1 --stop 5000 --dt 1"
  "seed002_kevlar_explicit|$SEED002 $KEVLAR solver.method=2 --stop 5000 --dt 1"
  "deployment|--rate 2"
  "retrieval_to_min_length|tether.length=2000 reel.minLength=500 --rate -2 --stop 1000 --dt 5"
  "tension_mode|reel.mode=2 --tension 5"
  "tension_mode_lock|reel.mode=2 --tension 50 tether.length=2000 reel.minLength=1500 --stop 3000 --dt 5"
  "explicit|solver.method=2 --stop 1000"
  "break|$SEED002 $KEVLAR tether.breakingTension=8000 --stop 2000 --dt 1"
  "rigid_bodies|endA.rigid=true endB.rigid=true"
  "rigid_deployment|endA.rigid=true endB.rigid=true endB.attachment.x=1 endA.attachment.y=0.5 endA.initialRate.z=0.01 --rate 1 --stop 3000"
  "max_steps|solver.maxSteps=3"
  "max_steps_explicit_automatic|solver.method=2 solver.maxSteps=0 --dt 5000 --stop 5000"
  "max_steps_explicit|solver.method=2 solver.maxSteps=100 --dt 100 --stop 200"
  "fixed_a|endA.fixed=true --stop 3000"
  "uniform_gravity|gravity.model=2 tether.length=100 --stop 200 --dt 0.5"
  "eccentric_drag|orbit.eccentricity=0.3 orbit.inclination=1 atmosphere.model=2 orbit.altitude=250e3"
  "tension_rigid_break|reel.mode=2 --tension 5 endA.rigid=true endB.rigid=true tether.breakingTension=45 --stop 3000"
  "inputs|endA.rigid=true endB.rigid=true atmosphere.model=2 orbit.altitude=300e3 magnetic.tilt=0.2 --current 1.5 --thrust-a 0.1,0,0.02 --thrust-b 0,0.5,0 --torque-a 0,0,0.001 --torque-b 0.001,0,0 --stop 3000"
  "inputs_fixed_uniform|gravity.model=2 tether.length=100 endA.fixed=true endB.rigid=true --thrust-b 0.5,0.2,0 --torque-b 0,0.01,0 --stop 100 --dt 0.5"
)

for tree in "$other" "$this"; do
  (cd "$tree" && cargo build --release --example native_run)
done
status=0
for entry in "${scenarios[@]}"; do
  name=${entry%%|*}
  read -ra args <<< "${entry#*|}"
  for side in other this; do
    tree=$other
    [[ $side == this ]] && tree=$this
    # The wall-clock line is the only one allowed to differ.
    "$tree/target/release/examples/native_run" --full "${args[@]}" 2>&1 | grep -v '^wall ' > "$out/$side.txt" || true
  done
  if cmp -s "$out/other.txt" "$out/this.txt"; then
    printf 'identical  %-30s %6d lines\n' "$name" "$(wc -l < "$out/this.txt")"
  else
    printf 'DIFFERENT  %-30s\n' "$name"
    diff "$out/other.txt" "$out/this.txt" | head -5
    status=1
  fi
done
exit $status

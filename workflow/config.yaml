# The main job's settings (scripts/reproduce.sh runs the workflow with them). Paths are relative
# to the working directory, the repository's root unless snakemake --directory says otherwise.
strad: build/strad
reports: reports
python: /usr/bin/python3

# The sweeps' reference of every scene (strad reference): path tracing at the evaluation grid's
# points (docs/accuracy.md, "Which reference judges"), whose standard error, its self-error, is
# known at every point. The reference's file name carries a key made of these settings and the
# scene file's bytes, so a reference is recomputed only when one of them changes, never because
# the binary did: a reference is a converged answer, not a speed. Bump `generation` when the
# answer changes (a fix in the tracer, say).
reference:
  generation: 3
  method: path-tracing
  stride: 5
  grid_spacing: 0.25
  paths: 8192
  seed: 1
# Per scene, settings that differ from `reference` (and so its key): the small scenes' grids see
# a 0.55 m wall; their errors are smaller, so their noise must be too (a quarter of the smallest
# error swept, docs/accuracy.md).
reference_by_scene:
  cornell-moving: {grid_spacing: 0.025, paths: 16384}
  blocker-blink: {grid_spacing: 0.05, paths: 65536}
# The reference each one is cross-checked against (its `cross_check`, paper.md section 1): the
# frame-by-frame solve at fine settings that judged the sweeps before path tracing, kept under
# the same key. The small scenes refine to a scene-relative default min area far under ACTOR's
# (4e-5 m^2 in the 0.55 m box), so theirs go 8x finer than that.
cross_check:
  generation: 2
  stride: 5
  eps: 0.0001
  min_area: 0.0005
  grid_spacing: 0.25
  coarser_factor: 2
cross_check_by_scene:
  cornell-moving: {min_area: 5.0e-6, grid_spacing: 0.025}
  blocker-blink: {min_area: 6.3e-6, grid_spacing: 0.05}

# The sweeps: every scene below, each mode at every combination of its lists in the profile's
# grid, one solve a job (strad solve --reference), assembled by strad sweep --collect.
# `profile` picks the grid: `default`, sized for the main job's 15 minutes on 2 cores, or
# `full` (snakemake --config profile=full), every oracle and both time bases over three eps,
# each solve the median of 3 runs: some 80 minutes on 2 cores, or a cluster's (workflow/profiles/slurm).
profile: default
sweeps:
  scenes:
    actor: scenes/actor.json
    light: scenes/light.json
    # The oracle comparison's: a moving object in a closed room, and a shadow that
    # lasts one frame (frame 10, a reference frame).
    cornell-moving: scenes/cornell-moving.json
    blocker-blink: scenes/analytic/blocker-blink.json
  threads: 1            # per solve: two solves side by side on 2 cores time the same work alike
  # Besides each profile's error levels, every sweep reports the error of frame by frame at its
  # defaults (its run at eps 0.001 and the default min area); its default_runs name each mode's
  # run at its defaults (space-time's at eps 0.0005).
  profiles:
    # Each mode's default run and one coarser step (frame by frame eps 0.002, space-time 0.001),
    # which bracket frame by frame's default error on every scene, with `bf` (space-time's
    # default oracle) under both time bases and `bf-uniform` under the linear one (its constant
    # runs, some 100 s of a core, are the full profile's). Frame by frame's eps 0.0005 alone
    # would take 6 of the 15 minutes (ACTOR 148 s, LIGHT 196 s on one thread).
    # Against the path-traced references both fronts of ACTOR and LIGHT bracket 22 % (frame by
    # frame 21 to 25 %, space-time 18 to 24 %).
    default:
      error_levels: [0.22]
      repeats: 1        # each solve timed once (a run of the full grid's repeats would not fit)
      modes:
        static:
          eps: [0.002, 0.001]
          # `default`: the scene-relative default (--min-area-fraction), 0.004 m^2 on ACTOR
          min_area: [default]
          oracle: [bf]
        spacetime:
          eps: [0.001, 0.0005]
          min_area: [default]
          oracle: [bf, bf-uniform]
          time_basis: [constant, linear]
          # The constant basis with `bf` alone: against `bf+linear`, what the basis does.
          time_basis_by_oracle:
            bf-uniform: [linear]
    # Its finer runs (frame by frame at eps 0.0005, space-time at 0.00025) reach below the
    # default profile's fronts: 22 % and a step below.
    full:
      error_levels: [0.2, 0.22]
      repeats: 3        # each solve's time the median of 3 runs (strad solve --repeat)
      modes:
        static:
          eps: [0.002, 0.001, 0.0005]
          min_area: [default]
          oracle: [bf]
        spacetime:
          eps: [0.001, 0.0005, 0.00025]
          min_area: [default]
          # bf-overlay is bf with the other policy for competing subdivisions (overlays).
          oracle: [bf, bf-uniform, bf-overlay, volumes, bounded, bf-receiver]
          # Both time bases (docs/formulation.md, section 8) with the BF oracles, which differ
          # in where they sample and how they split; the bounding and budget oracles keep the
          # constant basis.
          time_basis: [constant, linear]
          time_basis_by_oracle:
            volumes: [constant]
            bounded: [constant]
            bf-receiver: [constant]
          # These refine far more at a given eps (ACTOR, 2 threads: volumes 100 s and 11.4M
          # links at eps 0.001, bounded 85 s and 2.4M at 0.002, bf-receiver over 150 s at
          # 0.002; bf at 0.001 takes 11 s; LIGHT, 1 thread: volumes 1137 s at eps 0.001).
          eps_by_oracle:
            volumes: [0.004, 0.002]
            bounded: [0.004, 0.002]
            bf-receiver: [0.004, 0.002]
          scenes_by_oracle:
            bf-receiver: [cornell-moving, blocker-blink]

# The paper's comparison besides the sweeps: bench (which times each mode's direct light as
# well, timing.direct_s), lifetimes, doubling, side-by-side renders and reports/paper.md.
main_job:
  enabled: true
  scenes: [actor, light]
  doubling_scenes: [actor, actor-150]
  doubling_runs: 3
  threads: 2            # timed alone: these jobs take every core of a 2-core machine
  # The jobs whose time is no result (the renders, the movies, the link lifetimes): one thread
  # each, two side by side on 2 cores, which frame by frame's solves fill better than one
  # solve on two threads (ACTOR at eps 0.001: 95 s on one thread, 59 s on two).
  untimed_threads: 1
  # As the paper compares them: both modes at one eps, frame by frame's default, though
  # space-time's own default is finer (the sweeps compare them at equal error and report
  # each mode's default run).
  eps: 0.001
  # The renders and movies show the sweep runs at that eps and the default min area, frame by
  # frame's with this variant and space-time's with this one (each mode's default oracle and
  # time basis on ACTOR and LIGHT). Those runs save their solutions (strad solve
  # --save-solution) and the renders read them (strad render --solution): nothing is solved a
  # second time to be seen. The profile must sweep both runs.
  rendered_variants: {static: bf, spacetime: bf+linear}
  energy_thresholds: [0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5]
  # The seams of windows: each scene in space-time at its defaults (bf+linear) in windows of
  # `window_frames` (two seams in 75 frames), against the reference, beside the sweep's run of
  # the same variant at the same settings over the whole animation.
  seams:
    scenes: [actor, light]
    variants: [bf+linear]
    window_frames: 25
  # Long animations: ACTOR played forth and back (scripts/make_scenes.py --long-actor) to each
  # length, solved in space-time at the eps above, in a process of its own each: whole where
  # one hierarchy fits comfortably, and in windows of `window_frames` (docs/formulation.md,
  # section 10).
  lengths:
    whole: [75, 300]
    windows: [300, 3000]
    window_frames: 150

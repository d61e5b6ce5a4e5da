"""The paper's figures (Damez & Sillion 1999, section 4 and Table 1)."""

# Per scene: the frame-by-frame time (per frame, times the frame count), the space-time time,
# both memories in MB, the indirect lighting's speedup and Table 1's constant shares (%).
PAPER = {
    "actor": {"frames": 75, "static_per_frame_s": 11.5, "static_s": 862, "spacetime_s": 335,
              "speedup": 2.57, "static_mb": 11, "spacetime_mb": 112, "memory_ratio": 10,
              "indirect_speedup": 4, "direct_constant": 69.1, "indirect_constant": 49.5},
    "light": {"frames": 75, "static_per_frame_s": 18.1, "static_s": 1357, "spacetime_s": 671,
              "speedup": 2.02, "static_mb": 14.3, "spacetime_mb": 237, "memory_ratio": 17,
              "indirect_speedup": 3, "direct_constant": 63.9, "indirect_constant": 42.7},
}
PAPER_DOUBLING = {"time": 55, "memory": 60}  # percent increase, space-time, 75 -> 150 frames

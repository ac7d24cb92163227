image: intel_slamnav.png
mode: trinary
resolution: 0.05
origin: [-21.95, -25.15, 0]
negate: 0
occupied_thresh: 0.650
free_thresh: 0.196

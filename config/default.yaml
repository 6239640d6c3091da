# landmarker configuration. Every key, its meaning, unit and default value.
# Override with --config FILE (any subset of keys) and --set section.key=value.
# Regenerate this file with: landmarker print-config > config/default.yaml

# point-cloud reading
io:
  # cloud file format; auto = by extension and magic bytes (one of: auto, pcd, ply, bin, xyz, las)
  format: "auto"
  # shift points to a local double-precision origin when |coordinate| exceeds this [m]
  shift_threshold: 10000.0

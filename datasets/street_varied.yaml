# Scene of the extra training drives of the shipped classifier (tools/train_default_model.sh):
# the default street (datasets/street_default.yaml; keys not given here keep its values) with
# the tree variety real streets have and the default street lacks. Real single scans showed it:
# next to the simulated trees, real ones are wider and less line-like in their lower 2 m
# (staked young trees) and their trunks reach 1 m (old street trees). See the README's
# "Varied training trees".
trees:
  # share of trees held by stakes (leaning tripod or upright posts with boards)
  staked_fraction: 0.4
  # thickest trunk [m]
  max_trunk_diameter: 1.0

# Word-level synonyms for grounding plan regions to scene labels (methods/psl/plan_ground.cc).
# Each group lists words that name the same thing in these scenes; the first word is the canonical one.
# Words are compared after normalization (lower case, punctuation removed, singular).
groups:
  - [bin, container, compartment, receptacle, tray]   # not "box": "cereal box" is the cereal
  - [can, soda, coke, tin]
  - [milk, carton]
  - [bread, loaf, slice]
  - [gold, golden, yellow, brass]
  - [silver, grey, gray, metal, metallic]
  - [nut, ring, washer]
  - [peg, pole, post, rod, pin, dowel]
  - [cube, block, brick]
  - [handle, grip, knob, lever]
  - [door, gate]
  - [hole, slot, socket]
  - [burner, stove, hob]
  - [switch, toggle]
  - [kettle, teapot, pot]
  - [cabinet, cupboard]

# SayCan skill libraries, one per suite, in the paper's wording and order (App. E.4).
# Verbatim, including the paper's "bread slide" (sic) and "90 degree" / "90 degrees".
robosuite:
  - pick can
  - pick milk
  - pick cereal
  - pick bread slice
  - pick silver nut
  - pick gold nut
  - put can on/in X
  - put milk on/in X
  - put cereal on/in X
  - put bread slide on/in X
  - put silver nut on/in X
  - put gold nut on/in X
  - grasp door handle
  - turn door handle
  - pick cube
kitchen:
  - grasp vertical door handle for slide cabinet
  - move left
  - move right
  - grasp hinge cabinet
  - grasp top left burner with red tip
  - rotate top left burner with red tip 90 degree clockwise
  - rotate top left burner with red tip 90 degrees counterclockwise
  - push light switch knob left
  - push light switch knob right
  - grasp kettle
  - lift kettle
  - place kettle on/in X
  - grasp microwave handle
  - pull microwave handle
metaworld:
  - grasp cube
  - place cube on/in X
  - grasp hammer
  - place hammer
  - hit nail with hammer
  - grasp wrench
  - lift wrench
obstructed:
  - grasp can
  - place can in bin
  - insert table leg in X
  - move table leg
  - grasp cube
  - place cube on table
  - push cube

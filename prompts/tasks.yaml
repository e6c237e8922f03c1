# Every task of the paper's App. G: the harness task name, the name App. G prints, the suite (the key of
# saycan_skills.yaml), the task description (verbatim, including its typos) and the plan App. G reports
# for GPT-4 at temperature 0, as (object/region, stage termination condition) pairs.
# The kitchen multi-stage tasks (K-MS3/5/7/10) are not here: App. G gives no description or plan for them.
tasks:
  # G.1 Robosuite
  - {name: RS-Can, paper_name: RS-PickPlaceCan, suite: robosuite,
     description: "can goes into bin 1.",
     plan: [[can, grasp], [bin 1, place]]}
  - {name: RS-Cereal, paper_name: RS-PickPlaceCereal, suite: robosuite,
     description: "cereal goes into bin 3.",
     plan: [[cereal, grasp], [bin 3, place]]}
  - {name: RS-Milk, paper_name: RS-PickPlaceMilk, suite: robosuite,
     description: "milk goes into bin 2.",
     plan: [[milk, grasp], [bin 2, place]]}
  - {name: RS-Bread, paper_name: RS-PickPlaceBread, suite: robosuite,
     description: "bread slice goes into bin 4.",
     plan: [[bread slice, grasp], [bin 4, place]]}
  - {name: RS-CanBread, paper_name: RS-PickPlaceCanBread, suite: robosuite,
     description: "can goes into bin 1, bread slice in bin 4.",
     plan: [[can, grasp], [bin 1, place], [bread slice, grasp], [bin 4, place]]}
  - {name: RS-CerealMilk, paper_name: RS-PickPlaceCerealMilk, suite: robosuite,
     description: "milk goes into in bin 2, cereal in bin 3.",
     plan: [[cereal, grasp], [bin 3, place], [milk, grasp], [bin 2, place]]}
  - {name: RS-NutAssembly, paper_name: RS-NutAssembly, suite: robosuite,
     description: "The silver nut goes on the silver peg and the gold nut goes on the gold peg.",
     plan: [[silver nut, grasp], [silver peg, place], [gold nut, grasp], [gold peg, place]]}
  - {name: RS-NutSquare, paper_name: RS-NutAssemblySquare, suite: robosuite,
     description: "The gold nut goes on the gold peg.",
     plan: [[gold nut, grasp], [gold peg, place]]}
  - {name: RS-NutRound, paper_name: RS-NutAssemblyRound, suite: robosuite,
     description: "The silver nut goes on the silver peg.",
     plan: [[silver nut, grasp], [silver peg, place]]}
  - {name: RS-Lift, paper_name: RS-Lift, suite: robosuite,
     description: "lift the red cube.",
     plan: [[red cube, grasp]]}
  - {name: RS-Door, paper_name: RS-Door, suite: robosuite,
     description: "open the door.",
     plan: [[door handle, grasp]]}
  # G.2 Meta-World
  - {name: MW-Assembly, paper_name: MW-Assembly, suite: metaworld,
     description: "put the green wrench on the maroon peg.",
     plan: [[green wrench, grasp], [maroon peg, place]]}
  - {name: MW-Disassemble, paper_name: MW-Disassemble, suite: metaworld,
     description: "remove the green wrench from the peg.",
     plan: [[green wrench, grasp]]}
  - {name: MW-Hammer, paper_name: MW-Hammer, suite: metaworld,
     description: "use the red hammer to push in the nail.",
     plan: [[red hammer, grasp], [nail, push]]}
  - {name: MW-BinPick, paper_name: MW-Bin-Picking, suite: metaworld,
     description: "move the cube in the red bin into the blue bin.",
     plan: [[cube in red bin, grasp], [blue bin, place]]}
  # G.3 Kitchen
  - {name: K-Microwave, paper_name: Kitchen-Microwave, suite: kitchen,
     description: "pull the microwave door open.",
     plan: [[microwave door handle, open]]}
  - {name: K-Slide, paper_name: Kitchen-Slide, suite: kitchen,
     description: "use the rightmost vertical bar to slide the door.",
     plan: [[rightmost vertical bar, open]]}
  - {name: K-Light, paper_name: Kitchen-Light, suite: kitchen,
     description: "use the round knob to flick the light switch.",
     plan: [[knob, turn]]}
  - {name: K-Burner, paper_name: Kitchen-Burner, suite: kitchen,
     description: "rotate the top left burner with the red tip.",
     plan: [[top left burner with the red tip, turn]]}
  - {name: K-Kettle, paper_name: Kitchen-Kettle, suite: kitchen,
     description: "move the kettle forward.",
     plan: [[kettle, push]]}
  # G.4 Obstructed Suite
  - {name: OS-Lift, paper_name: OS-Lift, suite: obstructed,
     description: "lift red can from wooden bin.",
     plan: [[red can, grasp]]}
  - {name: OS-Assembly, paper_name: OS-Assembly, suite: obstructed,
     description: "move the table leg, which is already in your hand, into the empty hole.",
     plan: [[empty hole, place]]}
  - {name: OS-Push, paper_name: OS-Push, suite: obstructed,
     description: "push the red block onto the green circle.",
     plan: [[red block, grasp]]}

# Naming check set, a fifth house in mixed conventions, named the way a merged scene graph
# names things: AI2-THOR / ProcTHOR CamelCase types (`SideTable`, `CounterTop`, `ShelvingUnit`,
# `GarbageCan`, `DogBed`, `ToiletPaperHanger`) beside Housekeep / HSSD / LVIS snake_case
# (`bottom_cabinet`, `shoe_rack`, `toy_airplane`, `candle_holder`) and free text as
# open-vocabulary detectors give it: LVIS and ScanNet200 names in words, LVIS's senses in
# brackets (`orange (fruit)`, `clippers (for plants)`), Objects365 names as published
# (`Head Phone`, `Rice Cooker`, `Potted Plant`), in one graph, room names mixed too. HELD OUT:
# written and committed before any judge ran on it, to be measured once per candidate, never
# used to choose one.
#
# What it is: a ProcTHOR-style single-floor house of six rooms (Kitchen, LivingRoom, master
# bedroom, kids_room, Bathroom, Garage): no hallway, home office, dining room, laundry room,
# utility room, pantry or storage room. The family eats in the kitchen's dining corner (its
# `DiningTable`); the kitchen has upper and lower cabinets, a dishwasher and the house's
# `GarbageCan`. The garage is the everyday entry from the car, the laundry and the store: by the
# door into the house a coat rack, a shoe rack and a bench where bags and keys are put down;
# the washer and dryer with a `Cabinet` above them for the laundry and cleaning things; the
# storage shelves for the sports, garden and camping gear; the toolbox; the recycling bin. The
# house's only desk stands in the master bedroom (its `SideTable` is the nightstand, its
# `closet` holds the clothes, the `LaundryHamper` the worn ones); the living room has its own
# `SideTable` beside the sofa and the dog's bed; the child's toys are kept in the kids' room's
# basket and shelving unit; the bathroom has a counter and a cabinet. For each object, the
# places where a tidy person would put it away in THIS house (used tableware may go into the
# dishwasher, worn clothes into the hamper).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (ai2thor.yaml,
# lvis.yaml, hssd.yaml, housekeep.yaml's train objects and receptacles, scannet200.yaml and
# objects365.yaml; ScanNet's and LVIS's words written with spaces or underscores, as a merged
# graph would), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (everyday words such
# as `cushion` are on those lists too, as on the public ones). At most a third of its object
# names are also in mixed.yaml, mixed2.yaml, mixed3.yaml or mixed4.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, top_cabinet, bottom_cabinet, Drawer, kitchen_sink, stove, dishwasher, DiningTable, GarbageCan]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, SideTable, TVStand, bookcase, DogBed]
  master bedroom: [Bed, SideTable, Dresser, closet, Desk, LaundryHamper]
  kids_room: [bunk_bed, wardrobe, ShelvingUnit, basket]
  Bathroom: [Toilet, bathroom counter, bathroom cabinet, Bathtub, TowelHolder, ToiletPaperHanger]
  Garage: [coat rack, shoe_rack, bench, washer, dryer, Cabinet, shelves, toolbox, recycling bin]
objects:
  # kitchen things (the dining corner's DiningTable)
  Lettuce: [Kitchen/Fridge]
  hot sauce: [Kitchen/Fridge, Kitchen/top_cabinet]
  WineBottle: [Kitchen/Fridge, Kitchen/bottom_cabinet, Kitchen/top_cabinet]
  Pasta: [Kitchen/top_cabinet]
  orange (fruit): [Kitchen/CounterTop, Kitchen/DiningTable, Kitchen/Fridge]
  Pot: [Kitchen/bottom_cabinet, Kitchen/stove]
  Ladle: [Kitchen/Drawer, Kitchen/CounterTop]
  ButterKnife: [Kitchen/Drawer, Kitchen/dishwasher]
  SaltShaker: [Kitchen/CounterTop, Kitchen/DiningTable, Kitchen/top_cabinet]
  Rice Cooker: [Kitchen/CounterTop, Kitchen/bottom_cabinet]
  place mat: [Kitchen/Drawer, Kitchen/DiningTable]
  # the dog's things (its lead hangs by the garage door)
  dog_collar: [Garage/coat rack, Garage/bench]
  # living room things, decor and plants
  cushion: [LivingRoom/Sofa, LivingRoom/ArmChair]
  TissueBox: [LivingRoom/SideTable, LivingRoom/CoffeeTable, master bedroom/SideTable, Bathroom/bathroom counter]
  hardback book: [LivingRoom/bookcase, master bedroom/SideTable]
  Potted Plant: [LivingRoom/SideTable, LivingRoom/bookcase, LivingRoom/TVStand]
  flower_arrangement: [Kitchen/DiningTable, LivingRoom/CoffeeTable, LivingRoom/SideTable]
  candle_holder: [LivingRoom/SideTable, LivingRoom/CoffeeTable, LivingRoom/bookcase, Kitchen/DiningTable]
  # electronics (the only desk is the master bedroom's)
  Laptop: [master bedroom/Desk]
  computer keyboard: [master bedroom/Desk]
  Head Phone: [master bedroom/Desk, master bedroom/SideTable]
  cellular telephone: [master bedroom/SideTable, master bedroom/Desk]
  # bedroom things (the bedroom's SideTable is its nightstand)
  earring: [master bedroom/Dresser, master bedroom/SideTable]
  Tie: [master bedroom/closet, master bedroom/Dresser]
  trousers: [master bedroom/closet, master bedroom/Dresser, master bedroom/LaundryHamper]
  bedspread: [master bedroom/Bed, master bedroom/closet]
  bathrobe: [master bedroom/closet, Bathroom/TowelHolder]
  lip balm: [master bedroom/SideTable, master bedroom/Dresser, Bathroom/bathroom cabinet]
  # toys (the kids' room)
  stuffed animal: [kids_room/bunk_bed, kids_room/basket, kids_room/ShelvingUnit]
  toy_airplane: [kids_room/basket, kids_room/ShelvingUnit]
  piggy bank: [kids_room/ShelvingUnit]
  # bathroom things
  Towel: [Bathroom/TowelHolder, Bathroom/bathroom cabinet]
  ToiletPaper: [Bathroom/ToiletPaperHanger, Bathroom/bathroom cabinet]
  gargle: [Bathroom/bathroom counter, Bathroom/bathroom cabinet]
  nailfile: [Bathroom/bathroom cabinet, master bedroom/Dresser]
  curling iron: [Bathroom/bathroom cabinet, master bedroom/Dresser]
  # medicine
  inhaler: [Bathroom/bathroom cabinet, master bedroom/SideTable]
  bandage: [Bathroom/bathroom cabinet]
  # desk and paper things (the master bedroom's desk)
  Stapler: [master bedroom/Desk]
  notepad: [master bedroom/Desk]
  rubber band: [master bedroom/Desk, Kitchen/Drawer]
  # cleaning things
  sponge: [Kitchen/kitchen_sink, Kitchen/bottom_cabinet]
  GarbageBag: [Kitchen/bottom_cabinet, Kitchen/Drawer, Garage/Cabinet]
  Cloth: [Garage/Cabinet, Kitchen/bottom_cabinet]
  # laundry things (the washer and dryer in the garage)
  detergent: [Garage/Cabinet, Garage/washer]
  Hanger: [master bedroom/closet, Garage/Cabinet]
  # things kept by the door from the car (the garage)
  key: [Garage/bench, Garage/coat rack, Kitchen/CounterTop]
  parka: [Garage/coat rack, master bedroom/closet]
  Boots: [Garage/shoe_rack]
  sandal (type of shoe): [Garage/shoe_rack, master bedroom/closet]
  shopping bag: [Garage/bench, Kitchen/bottom_cabinet]
  WateringCan: [Garage/shelves]
  # tools (the garage's toolbox and shelves)
  mallet: [Garage/toolbox, Garage/shelves]
  paintbrush: [Garage/shelves, Garage/toolbox]
  clippers (for plants): [Garage/shelves, Garage/toolbox]
  # sports things (the garage's shelves)
  frisbee: [Garage/shelves, kids_room/basket]
  softball: [Garage/shelves, kids_room/basket]
  Dumbbell: [Garage/shelves]

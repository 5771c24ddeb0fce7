# Naming check set, a sixth house in mixed conventions, named the way a merged scene graph
# names things: AI2-THOR / ProcTHOR CamelCase types (`CounterTop`, `SideTable`, `DogBed`,
# `TowelHolder`, `WateringCan`, `VacuumCleaner`) beside Housekeep / HSSD / LVIS / ScanNet200
# snake_case (`kitchen_sink`, `spice_rack`, `filing_cabinet`, `bathroom_vanity`, `shoe_rack`,
# `pet_food_supplement`) and free text as open-vocabulary detectors give it: LVIS and
# ScanNet200 names in words, LVIS's senses in brackets (`cayenne (spice)`, `slipper (footwear)`),
# Objects365 names as published (`Cutting/chopping Board`, `Hair Dryer`, `Pliers`), in
# one graph, room names mixed too. HELD OUT: written and committed before any judge ran on it,
# to be measured once per candidate, never used to choose one.
#
# What it is: a ProcTHOR-style farmhouse of eight rooms (Kitchen, pantry, LivingRoom,
# master_bedroom, guest bedroom, Bathroom, boot room, tool_shed): no garage, kids' room, home
# office, dining room, hallway, laundry room, utility room or storage room. The family eats at
# the farmhouse kitchen's `kitchen_table`; the kitchen has a range (`stove`), a dishwasher, a
# spice rack and wall and floor cupboards (its `kitchen cabinet`); the walk-in pantry beside it
# has the larder shelves, a crate for the potatoes and onions and the recycling bin. The back
# door from the yard opens into the boot room, which is the mudroom and the laundry: a coat
# rack, a shoe rack and a bench by the door, the washing machine and the clothes dryer, the tall
# `Cabinet` for the laundry and cleaning things and the vacuum, and the farm dog's bed. There is
# no garage: the tools, the garden things and the sports and fishing gear are kept in the tool
# shed across the yard (a pegboard, a toolbox, shelves and a storage bin). The house's only
# desk stands in the guest bedroom, which doubles as the farm office (a `filing_cabinet`, a
# bookshelf); its `bed` and `nightstand` are the guests'. The master bedroom's `SideTable` is
# its nightstand, the living room's stands beside the sofa; the living room has a fireplace
# whose mantel holds the photos and ornaments, and a basket where the visiting grandchildren's
# toys are kept; the bathroom has a vanity and a wall cabinet. For each object, the places where
# a tidy person would put it away in THIS house (used tableware may go into the dishwasher, worn
# clothes into the laundry basket), the best first.
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (ai2thor.yaml,
# lvis.yaml, hssd.yaml, housekeep.yaml's train objects and receptacles, scannet200.yaml and
# objects365.yaml; ScanNet's and LVIS's words written with spaces or underscores, as a merged
# graph would), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as on the public ones). At most a third of its object
# names are also in mixed.yaml, mixed2.yaml, mixed3.yaml, mixed4.yaml or mixed5.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, kitchen cabinet, Drawer, kitchen_sink, stove, dishwasher, kitchen_table, GarbageCan, spice_rack]
  pantry: [Shelf, crate, recycling bin]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, SideTable, TVStand, bookcase, fireplace, basket]
  master_bedroom: [Bed, SideTable, Dresser, wardrobe, laundry basket]
  guest bedroom: [bed, nightstand, Desk, bookshelf, filing_cabinet, closet]
  Bathroom: [Toilet, bathroom_vanity, bathroom cabinet, Bathtub, TowelHolder]
  boot room: [coat rack, shoe_rack, bench, washing machine, clothes dryer, Cabinet, DogBed]
  tool_shed: [pegboard, toolbox, shelves, storage bin]
objects:
  # kitchen things (the family eats at the kitchen_table)
  yogurt: [Kitchen/Fridge]
  Kettle: [Kitchen/stove, Kitchen/CounterTop]
  rolling pin: [Kitchen/Drawer, Kitchen/kitchen cabinet]
  Cutting/chopping Board: [Kitchen/CounterTop, Kitchen/kitchen cabinet]
  Spatula: [Kitchen/Drawer, Kitchen/dishwasher]
  pepper mill: [Kitchen/kitchen_table, Kitchen/spice_rack, Kitchen/CounterTop]
  cayenne (spice): [Kitchen/spice_rack, Kitchen/kitchen cabinet, pantry/Shelf]
  dishrag: [Kitchen/kitchen_sink, Kitchen/Drawer]
  # the pantry's larder shelves, vegetable crate and recycling bin
  Potato: [pantry/crate, pantry/Shelf]
  onion: [pantry/crate, pantry/Shelf]
  jam: [pantry/Shelf, Kitchen/kitchen cabinet, Kitchen/Fridge]
  olive oil: [Kitchen/kitchen cabinet, Kitchen/CounterTop, pantry/Shelf]
  AluminumFoil: [Kitchen/Drawer, Kitchen/kitchen cabinet, pantry/Shelf]
  Newspaper: [pantry/recycling bin, LivingRoom/CoffeeTable]
  # living room things, decor and electronics
  RemoteControl: [LivingRoom/CoffeeTable, LivingRoom/TVStand, LivingRoom/SideTable]
  Statue: [LivingRoom/fireplace, LivingRoom/bookcase, LivingRoom/SideTable]
  flower_arrangement: [LivingRoom/SideTable, Kitchen/kitchen_table, LivingRoom/CoffeeTable, LivingRoom/fireplace]
  paperback book: [LivingRoom/bookcase, guest bedroom/bookshelf, master_bedroom/SideTable]
  joystick: [LivingRoom/TVStand, LivingRoom/CoffeeTable, guest bedroom/Desk]
  picture_frame: [LivingRoom/fireplace, LivingRoom/SideTable, LivingRoom/bookcase, master_bedroom/Dresser]
  # the grandchildren's toys (the living room's basket)
  toy_vehicle: [LivingRoom/basket]
  puppet: [LivingRoom/basket]
  crayon: [LivingRoom/basket, guest bedroom/Desk, Kitchen/Drawer]
  # bedroom things (the master bedroom's SideTable is its nightstand)
  Watch: [master_bedroom/SideTable, master_bedroom/Dresser]
  nightshirt: [master_bedroom/Dresser, master_bedroom/Bed, master_bedroom/laundry basket]
  cardigan: [master_bedroom/wardrobe, master_bedroom/Dresser, master_bedroom/laundry basket]
  slipper (footwear): [master_bedroom/wardrobe, boot room/shoe_rack]
  inhaler: [master_bedroom/SideTable, Bathroom/bathroom cabinet]
  quilt: [guest bedroom/bed, guest bedroom/closet, master_bedroom/Bed]
  # bathroom things and medicine
  toothpaste: [Bathroom/bathroom_vanity, Bathroom/bathroom cabinet]
  SoapBottle: [Bathroom/bathroom_vanity, Bathroom/Bathtub, Kitchen/kitchen_sink]
  bath_towel: [Bathroom/TowelHolder, Bathroom/bathroom cabinet]
  dental_floss: [Bathroom/bathroom cabinet, Bathroom/bathroom_vanity]
  Hair Dryer: [Bathroom/bathroom cabinet, Bathroom/bathroom_vanity, master_bedroom/Dresser]
  shaver (electric): [Bathroom/bathroom cabinet, Bathroom/bathroom_vanity]
  Plunger: [Bathroom/Toilet, Bathroom/bathroom_vanity]
  # desk and paper things (the only desk is the guest bedroom's, the farm office)
  Laptop: [guest bedroom/Desk]
  Stapler: [guest bedroom/Desk, guest bedroom/filing_cabinet]
  binder: [guest bedroom/bookshelf, guest bedroom/filing_cabinet, guest bedroom/Desk]
  headset: [guest bedroom/Desk]
  # the boot room: the back door, the laundry, the cleaning things, the dog
  raincoat: [boot room/coat rack]
  Boots: [boot room/shoe_rack]
  KeyChain: [boot room/coat rack, boot room/bench, Kitchen/Drawer]
  walking_stick: [boot room/coat rack, boot room/bench]
  heavy duty gloves: [boot room/bench, tool_shed/shelves, boot room/coat rack]
  iron (for clothing): [boot room/Cabinet]
  VacuumCleaner: [boot room/Cabinet]
  SprayBottle: [boot room/Cabinet, Kitchen/kitchen cabinet, Bathroom/bathroom_vanity]
  dog_collar: [boot room/coat rack, boot room/DogBed]
  pet_food_supplement: [pantry/Shelf, boot room/Cabinet]
  # the tool shed: tools, garden things, sports and fishing gear
  handsaw: [tool_shed/pegboard, tool_shed/toolbox]
  Pliers: [tool_shed/toolbox, tool_shed/pegboard]
  pitchfork: [tool_shed/pegboard]
  garden hose: [tool_shed/pegboard, tool_shed/shelves, tool_shed/storage bin]
  WateringCan: [tool_shed/shelves, tool_shed/storage bin]
  fishing_rod: [tool_shed/pegboard, tool_shed/shelves]
  TennisRacket: [tool_shed/storage bin, tool_shed/shelves]
  soccer_ball: [tool_shed/storage bin, LivingRoom/basket]

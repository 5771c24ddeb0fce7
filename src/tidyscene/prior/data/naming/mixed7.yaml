# Naming check set, a seventh house in mixed conventions, named the way a merged scene graph
# names things: AI2-THOR / ProcTHOR CamelCase types (`CounterTop`, `SideTable`, `ShelvingUnit`,
# `HandTowelHolder`, `ToiletPaperHanger`, `TennisRacket`) beside Housekeep / HSSD / LVIS /
# ScanNet200 snake_case (`top_cabinet`, `console_table`, `washer_dryer`, `dumbbell_rack`,
# `battery_charger`, `fitness_tracker_wristband`) and free text as open-vocabulary detectors
# give it: LVIS and ScanNet200 names in words, LVIS's senses in brackets (`shaver (electric)`,
# `mat (gym equipment)`, `clippers (for plants)`), Objects365 names as published
# (`High Heels`, `Electric Drill`, `Luggage`), in one graph, room names mixed too. HELD OUT:
# written and committed before any judge ran on it, to be measured once per candidate, never
# used to choose one.
#
# What it is: a ProcTHOR-style duplex apartment on two floors and a basement cage, nine rooms
# (Kitchen, LivingRoom, half_bath, loft bedroom, walk-in closet, Bathroom, home_gym, Balcony,
# bike storage): no dining room, hallway, home office, kids' room, laundry room, utility room,
# garage or shed. Downstairs the front door opens straight into the open-plan LivingRoom: by the
# door a coat rack, a shoe rack and a `console_table` where keys and the dog's collar are put
# down; at the window end the `DiningTable` where the couple and their toddler eat; the sofa's
# `SideTable`, the TV stand, a bookshelf, the toddler's toy basket and the dog's bed. The
# Kitchen has upper cabinets (dishes, glasses, food, medicines), lower cabinets (pots, the pet's
# food, the cleaning things under the sink), a dishwasher, the house's `GarbageCan` and
# recycling bin, and a tall `Cabinet` that is the broom cupboard (the vacuum, the broom). The
# half_bath downstairs has only a toilet and a washbasin with a small cabinet under it. Upstairs
# the loft bedroom holds the bed, the nightstand (its `SideTable`), the toddler's crib and the
# house's only desk with its shelving unit; the walk-in closet off it keeps the clothes (a
# dresser, shelves, a closet rod, a shoe rack), the `LaundryHamper` and the stacked
# `washer_dryer` with the laundry things on its shelf; the Bathroom has a vanity, a cabinet, a
# shower and a towel holder; the spare room is the home_gym (a dumbbell rack, a treadmill, a
# weight bench, a shelf). The Balcony is the only garden: pots and plants, a table, a deck
# chair, a crate and a shelf for the garden things. The bike storage is the flat's cage in the
# basement: the bikes' rack, shelves for the suitcases and camping things, a pegboard, a
# toolbox and a storage bin. For each object, the places where a tidy person would put it away
# in THIS house (used tableware may go into the dishwasher, worn clothes into the hamper), the
# best first.
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (ai2thor.yaml,
# lvis.yaml, hssd.yaml, housekeep.yaml's train objects and receptacles, scannet200.yaml and
# objects365.yaml; ScanNet's and LVIS's words written with spaces or underscores, as a merged
# graph would), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as on the public ones). At most a third of its object names are also
# in mixed.yaml, mixed2.yaml, mixed3.yaml, mixed4.yaml, mixed5.yaml or mixed6.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, top_cabinet, bottom_cabinet, Drawer, kitchen_sink, stove, dishwasher, Cabinet, GarbageCan, recycling bin]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, SideTable, TVStand, bookshelf, DiningTable, basket, DogBed, console_table, coat rack, shoe_rack]
  half_bath: [Toilet, washbasin, HandTowelHolder, ToiletPaperHanger, Cabinet]
  loft bedroom: [Bed, SideTable, Desk, ShelvingUnit, crib]
  walk-in closet: [Dresser, Shelf, closet rod, shoe_rack, LaundryHamper, washer_dryer]
  Bathroom: [Toilet, bathroom_vanity, bathroom cabinet, shower, TowelHolder]
  home_gym: [dumbbell_rack, treadmill, bench, Shelf]
  Balcony: [table, deck chair, crate, Shelf]
  bike storage: [rack, shelves, pegboard, toolbox, storage bin]
objects:
  # kitchen things (the couple eat at the LivingRoom's DiningTable)
  butter: [Kitchen/Fridge]
  milk: [Kitchen/Fridge]
  PepperShaker: [LivingRoom/DiningTable, Kitchen/CounterTop, Kitchen/top_cabinet]
  AluminumFoil: [Kitchen/Drawer, Kitchen/bottom_cabinet]
  Mug: [Kitchen/top_cabinet, Kitchen/dishwasher]
  Toaster: [Kitchen/CounterTop]
  place mat: [Kitchen/Drawer, LivingRoom/DiningTable]
  scrubbing brush: [Kitchen/kitchen_sink, Kitchen/bottom_cabinet]
  # the dog's things
  pet_food_supplement: [Kitchen/bottom_cabinet, Kitchen/top_cabinet]
  dog_collar: [LivingRoom/coat rack, LivingRoom/console_table]
  # cleaning things (the kitchen's broom cupboard, under the sink)
  VacuumCleaner: [Kitchen/Cabinet]
  broom: [Kitchen/Cabinet]
  Cleaning Products: [Kitchen/bottom_cabinet, Kitchen/Cabinet]
  # the half bath downstairs and the bathroom upstairs
  SoapBottle: [half_bath/washbasin, Bathroom/bathroom_vanity, Kitchen/kitchen_sink]
  HandTowel: [half_bath/HandTowelHolder, Bathroom/TowelHolder]
  ToiletPaper: [half_bath/ToiletPaperHanger, half_bath/Cabinet, Bathroom/bathroom cabinet]
  Plunger: [half_bath/Toilet, Bathroom/Toilet, half_bath/Cabinet]
  ScrubBrush: [Bathroom/Toilet, half_bath/Toilet]
  dental floss: [Bathroom/bathroom cabinet, Bathroom/bathroom_vanity]
  hair_straightener: [Bathroom/bathroom_vanity, Bathroom/bathroom cabinet]
  shaver (electric): [Bathroom/bathroom cabinet, Bathroom/bathroom_vanity]
  bath towel: [Bathroom/TowelHolder, walk-in closet/Shelf]
  # medicine
  medicine: [Bathroom/bathroom cabinet, Kitchen/top_cabinet]
  inhaler: [loft bedroom/SideTable, Bathroom/bathroom cabinet]
  # cushions, the walk-in closet's clothes and the laundry at its washer_dryer
  cushion: [LivingRoom/Sofa, LivingRoom/ArmChair, loft bedroom/Bed]
  sweatshirt: [walk-in closet/Dresser, walk-in closet/Shelf, walk-in closet/LaundryHamper]
  belt: [walk-in closet/closet rod, walk-in closet/Dresser]
  High Heels: [walk-in closet/shoe_rack, LivingRoom/shoe_rack]
  Hanger: [walk-in closet/closet rod]
  detergent: [walk-in closet/Shelf, walk-in closet/washer_dryer]
  Luggage: [walk-in closet/Shelf, bike storage/shelves]
  # desk, paper and electronics (the only desk is the loft bedroom's)
  laptop computer: [loft bedroom/Desk]
  binder: [loft bedroom/ShelvingUnit, loft bedroom/Desk, LivingRoom/bookshelf]
  notepad: [loft bedroom/Desk, loft bedroom/ShelvingUnit]
  DeskLamp: [loft bedroom/Desk, loft bedroom/SideTable]
  tablet: [loft bedroom/Desk, loft bedroom/SideTable, LivingRoom/SideTable, LivingRoom/CoffeeTable]
  battery_charger: [loft bedroom/Desk, loft bedroom/ShelvingUnit, Kitchen/Drawer]
  joystick: [LivingRoom/TVStand, LivingRoom/CoffeeTable, loft bedroom/Desk]
  magazine: [LivingRoom/CoffeeTable, LivingRoom/bookshelf, Kitchen/recycling bin]
  # by the front door
  raincoat: [LivingRoom/coat rack, walk-in closet/closet rod]
  Sneakers: [LivingRoom/shoe_rack, walk-in closet/shoe_rack]
  key: [LivingRoom/console_table, LivingRoom/coat rack]
  # the toddler's toys (the toy basket, the crib)
  toy_vehicle: [LivingRoom/basket]
  rag doll: [LivingRoom/basket, loft bedroom/crib]
  # the basement's bike storage: bikes, tools, camping things
  bicycle: [bike storage/rack]
  helmet: [bike storage/shelves, bike storage/rack, LivingRoom/coat rack]
  wrench: [bike storage/toolbox, bike storage/pegboard]
  Electric Drill: [bike storage/shelves, bike storage/toolbox]
  sleeping bag: [bike storage/shelves, bike storage/storage bin, walk-in closet/Shelf]
  # sports things (the home gym)
  Dumbbell: [home_gym/dumbbell_rack]
  mat (gym equipment): [home_gym/Shelf, home_gym/bench]
  boxing glove: [home_gym/Shelf]
  TennisRacket: [home_gym/Shelf, bike storage/shelves, bike storage/storage bin]
  fitness_tracker_wristband: [loft bedroom/SideTable, home_gym/Shelf]
  # the balcony garden
  WateringCan: [Balcony/Shelf, Balcony/crate]
  clippers (for plants): [Balcony/Shelf, Balcony/crate, bike storage/pegboard]
  flowerpot: [Balcony/Shelf, Balcony/crate, Balcony/table]
  plant_saucer: [Balcony/Shelf, Balcony/crate]
  lantern: [Balcony/table, bike storage/shelves, Balcony/Shelf]
  # decor
  Statue: [LivingRoom/bookshelf, LivingRoom/console_table, LivingRoom/SideTable]

# Naming check set, a third plain-English house: ordinary lower-case words as a person would
# type them (`wine glass`, `shaving cream`, `duct tape`; receptacles `kitchen counter`,
# `chest of drawers`, `coat rack`, `storage bin`), every one a name of a public vocabulary (LVIS
# and HSSD names in words, ScanNet200 labels, Objects365 names lower-cased, Housekeep's train
# objects in words). HELD OUT: written and committed before any judge ran on it, to be
# measured once per candidate, never used to choose one.
#
# What it is: a six-room house (kitchen, bedroom, study, bathroom, garage, utility room) whose
# kitchen is open-plan and is the only sitting room: no living room, dining room, hallway,
# laundry room or child's room. The kitchen holds the dining table and, at its far end, the
# couch, the coffee table, the tv stand, a bookcase and a basket where the visiting
# grandchildren's toys are kept. The everyday door is the back door into the utility room,
# which has the washing machine, the dryer and the ironing board, the coat rack and shoe rack,
# a shelf for keys, gloves and caps, and the cabinet with the cleaning things and the dog's
# things. The study has the house's only desk; the garage has a pegboard and a toolbox for the
# tools, shelves, a storage bin for sports gear and the recycling bin. For each object, the
# places where a tidy person would put it away in THIS house (used tableware may go into the
# dishwasher, worn clothes into the hamper).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (everyday words such
# as `mug` are on those lists too, as on the public ones). At most a third of its object names
# are also in plain2.yaml.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen counter, refrigerator, cupboard, drawer, kitchen sink, stove, dishwasher, dining table, couch, coffee table, tv stand, bookcase, basket, trash can]
  bedroom: [bed, nightstand, chest of drawers, wardrobe, clothes hamper]
  study: [desk, file cabinet, bookshelf]
  bathroom: [toilet, bathroom vanity, shower, towel rack, bathroom cabinet]
  garage: [pegboard, toolbox, shelves, storage bin, recycling bin]
  utility room: [washing machine, clothes dryer, ironing board, laundry basket, cabinet, shelf, coat rack, shoe rack]
objects:
  # kitchen things
  butter: [kitchen/refrigerator]
  yogurt: [kitchen/refrigerator]
  bread: [kitchen/kitchen counter, kitchen/cupboard]
  apple: [kitchen/kitchen counter, kitchen/dining table, kitchen/refrigerator]
  mug: [kitchen/cupboard, kitchen/dishwasher]
  wine glass: [kitchen/cupboard, kitchen/dishwasher]
  spoon: [kitchen/drawer, kitchen/dishwasher]
  saucepan: [kitchen/cupboard, kitchen/stove]
  kettle: [kitchen/kitchen counter, kitchen/stove]
  tinfoil: [kitchen/drawer, kitchen/cupboard]
  dishwasher detergent: [kitchen/cupboard, kitchen/kitchen sink]
  # the sitting end of the kitchen, and the grandchildren's toys (the basket by the couch)
  remote control: [kitchen/coffee table, kitchen/tv stand, kitchen/couch]
  newspaper: [kitchen/coffee table, garage/recycling bin]
  gaming console: [kitchen/tv stand]
  vase: [kitchen/dining table, kitchen/bookcase, kitchen/coffee table]
  stuffed toy: [kitchen/basket]
  lego: [kitchen/basket, kitchen/bookcase]
  # bedroom things
  pillow: [bedroom/bed]
  pajamas: [bedroom/bed, bedroom/chest of drawers]
  bracelet: [bedroom/chest of drawers, bedroom/nightstand]
  shirt: [bedroom/wardrobe, bedroom/chest of drawers, bedroom/clothes hamper]
  spectacles: [bedroom/nightstand, study/desk]
  slippers: [bedroom/bed, bedroom/wardrobe, utility room/shoe rack]
  # bathroom things and medicine
  toothbrush: [bathroom/bathroom vanity, bathroom/bathroom cabinet]
  hairbrush: [bathroom/bathroom vanity, bathroom/bathroom cabinet, bedroom/chest of drawers]
  shaving cream: [bathroom/bathroom cabinet, bathroom/bathroom vanity]
  dental floss: [bathroom/bathroom cabinet, bathroom/bathroom vanity]
  bath towel: [bathroom/towel rack, bathroom/bathroom cabinet]
  medicine: [bathroom/bathroom cabinet, kitchen/cupboard]
  band aid: [bathroom/bathroom cabinet]
  # desk things and electronics (the only desk is the study's)
  stapler: [study/desk]
  pen: [study/desk]
  binder: [study/bookshelf, study/file cabinet]
  envelope: [study/desk, study/file cabinet]
  calculator: [study/desk]
  laptop: [study/desk]
  tablet: [study/desk, kitchen/coffee table, bedroom/nightstand]
  battery charger: [study/desk, kitchen/drawer, bedroom/nightstand]
  # cleaning and laundry things (the utility room)
  vacuum cleaner: [utility room/cabinet]
  dustpan: [utility room/cabinet]
  spray bottle: [utility room/cabinet, kitchen/cupboard]
  detergent: [utility room/washing machine, utility room/shelf, utility room/cabinet]
  clothespin: [utility room/cabinet, utility room/laundry basket, utility room/shelf]
  coat hanger: [bedroom/wardrobe, utility room/cabinet]
  # things kept by the back door, and the dog's things
  raincoat: [utility room/coat rack]
  shoe: [utility room/shoe rack, bedroom/wardrobe]
  key: [utility room/shelf, utility room/coat rack, kitchen/kitchen counter]
  gloves: [utility room/shelf, utility room/coat rack]
  baseball cap: [utility room/coat rack, utility room/shelf, bedroom/wardrobe]
  dog collar: [utility room/coat rack, utility room/shelf]
  pet food supplement: [utility room/cabinet, kitchen/cupboard]
  # tools (the garage)
  hammer: [garage/toolbox, garage/pegboard]
  screwdriver: [garage/toolbox, garage/pegboard, kitchen/drawer]
  wrench: [garage/toolbox, garage/pegboard]
  drill: [garage/shelves, garage/toolbox]
  duct tape: [garage/toolbox, garage/shelves, kitchen/drawer]
  watering can: [garage/shelves]
  # sports gear (the garage)
  basketball: [garage/storage bin]
  tennis racket: [garage/storage bin, garage/shelves, garage/pegboard]
  helmet: [garage/shelves, garage/pegboard, garage/storage bin]

# Naming check set, a fifth plain-English house: ordinary lower-case words as a person would
# type them (`peanut butter`, `paperback book`, `heavy duty gloves`; receptacles `kitchen sink`,
# `spice rack`, `storage box`, `pegboard`), every one a name of a public vocabulary (LVIS and
# HSSD names in words, ScanNet200 labels, Objects365 names lower-cased, Housekeep's train
# objects in words). HELD OUT: written and committed before any judge ran on it, to be measured
# once per candidate, never used to choose one.
#
# What it is: a small terraced house of eight rooms (kitchen, dining room, living room, bedroom,
# kids room, bathroom, a front porch and a garden shed) with no hallway, study, utility room,
# laundry room, storage room or garage, so the things of those rooms live elsewhere. The front
# door opens into the porch: a coat rack, a shoe rack, a hook by the door for the keys and the
# dog's collar, and a lift-top storage bench for gloves and mittens. The washing machine stands
# in the kitchen, whose cupboards are also the pantry (dry food, the dog's food, the detergent).
# The stairs rise from the living room, and the closet under them is the house's store: the
# vacuum cleaner, the mop, the ironing board, the suitcase. The dining room is also the homework
# and desk room: the house's only desk (the family computer and printer, the school things),
# its bookshelf, and a cabinet that is the sideboard (tablecloths, place mats, napkins,
# candles). The kids room is two brothers', 8 and 13: a bed, a chest of drawers, a shelf and a
# storage box for the toys, and no desk. The garden shed keeps the tools, the garden things and
# the sports gear: shelves, a toolbox, a pegboard and a storage bin. For each object, the places
# where a tidy person would put it away in THIS house (worn clothes may go into the laundry
# basket; batteries and the torch into the kitchen drawer).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as it is on the public ones). At most a third of its object names are
# also in plain2.yaml, at most a third in plain3.yaml and at most a third in plain4.yaml.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [counter, refrigerator, cupboard, drawer, kitchen sink, stove, spice rack, washing machine, trash can]
  dining room: [dining table, cabinet, desk, bookshelf]
  living room: [sofa, armchair, coffee table, tv stand, bookcase, closet, windowsill]
  bedroom: [bed, nightstand, dresser, wardrobe]
  kids room: [bed, chest of drawers, shelf, storage box]
  bathroom: [toilet, sink, bathtub, bathroom cabinet, towel rack, laundry basket]
  porch: [coat rack, shoe rack, bench, hook]
  shed: [shelves, toolbox, pegboard, storage bin]
objects:
  # kitchen things (the cupboards are the pantry too)
  pasta: [kitchen/cupboard]
  peanut butter: [kitchen/cupboard]
  sour cream: [kitchen/refrigerator]
  teapot: [kitchen/cupboard, kitchen/counter]
  teacup: [kitchen/cupboard]
  ladle: [kitchen/drawer]
  spatula: [kitchen/drawer]
  measuring cup: [kitchen/cupboard, kitchen/drawer]
  pot: [kitchen/cupboard, kitchen/stove]
  coffee maker: [kitchen/counter]
  sponge: [kitchen/kitchen sink]
  # the dining room's sideboard and table
  tablecloth: [dining room/cabinet]
  place mat: [dining room/cabinet, dining room/dining table]
  napkin: [dining room/cabinet, kitchen/drawer]
  candle: [dining room/cabinet, dining room/dining table]
  vase: [dining room/dining table, dining room/cabinet, living room/windowsill]
  # the dining room's desk (the house's only desk) and its bookshelf
  printer: [dining room/desk]
  keyboard: [dining room/desk]
  pencil sharpener: [dining room/desk]
  pencil box: [dining room/desk, kids room/shelf]
  paperback book: [dining room/bookshelf, living room/bookcase, bedroom/nightstand]
  battery: [kitchen/drawer, dining room/desk]
  # living room things
  phonograph record: [living room/tv stand, living room/bookcase]
  chessboard: [living room/bookcase, living room/tv stand, dining room/bookshelf]
  portable speaker: [living room/tv stand, living room/bookcase, kids room/shelf]
  plant: [living room/windowsill]
  picture frame: [living room/bookcase, dining room/bookshelf]
  # cleaning and laundry things (the closet under the stairs; the kitchen's washing machine)
  vacuum cleaner: [living room/closet]
  mop: [living room/closet]
  ironing board: [living room/closet]
  laundry detergent: [kitchen/cupboard, kitchen/washing machine]
  # bedroom things
  earring: [bedroom/dresser, bedroom/nightstand]
  wallet: [bedroom/nightstand, bedroom/dresser]
  belt: [bedroom/wardrobe, bedroom/dresser]
  dress: [bedroom/wardrobe, bathroom/laundry basket]
  suitcase: [bedroom/wardrobe, living room/closet]
  # the kids room's toys and things (no desk there)
  toy vehicle: [kids room/storage box, kids room/shelf]
  toy construction set: [kids room/storage box, kids room/shelf]
  trophy cup: [kids room/shelf, living room/bookcase]
  # bathroom things and medicine
  bath mat: [bathroom/bathtub, bathroom/towel rack]
  hair straightener: [bathroom/bathroom cabinet, bedroom/dresser]
  razorblade: [bathroom/bathroom cabinet]
  medicine: [bathroom/bathroom cabinet, kitchen/cupboard]
  # things kept in the porch, and the dog's things
  trench coat: [porch/coat rack]
  leather shoes: [porch/shoe rack, bedroom/wardrobe]
  umbrella: [porch/coat rack, porch/hook]
  key: [porch/hook]
  mitten: [porch/bench]
  dog collar: [porch/hook, porch/bench]
  pet food supplement: [kitchen/cupboard]
  # tools (the shed; the torch in the kitchen drawer or the closet under the stairs)
  handsaw: [shed/pegboard, shed/toolbox]
  flashlight: [kitchen/drawer, living room/closet]
  # garden things (the shed)
  shovel: [shed/pegboard]
  garden hose: [shed/pegboard, shed/shelves]
  flowerpot: [shed/shelves, living room/windowsill]
  heavy duty gloves: [shed/shelves, shed/toolbox, shed/pegboard]
  # sports gear (the shed's storage bin; the boys' balls in their toy box too)
  baseball glove: [shed/storage bin, kids room/shelf]
  tennis ball: [shed/storage bin, kids room/storage box]

# Naming check set, a seventh plain-English house: ordinary lower-case words as a person would
# type them (`tea bag`, `sewing machine`, `flower arrangement`; receptacles `dining table`,
# `chest of drawers`, `washing machine`, `storage box`), every one a name of a public vocabulary
# (LVIS and HSSD names in words, ScanNet200 labels, Objects365 names lower-cased, Housekeep's
# train objects in words). HELD OUT: written and committed before any judge ran on it, to be
# measured once per candidate, never used to choose one.
#
# What it is: an old two-up two-down country cottage of eight rooms, a retired woman's who sews
# and gardens and keeps a dog, and whose grandchildren visit. Downstairs a kitchen diner, a
# sitting room, a conservatory on the back and a cloakroom at the back door; upstairs the
# bedroom, a box room and a shower room; in the garden a potting shed. It has no hallway,
# dining room, study or office, kids room, utility room, laundry room or garage, and the
# shower room has no toilet, so the things of those rooms live elsewhere. She eats at the
# kitchen diner's dining table. The back door opens into the cloakroom, the cottage's only
# toilet: a coat rack, a shoe rack, a shelf for the keys and the dog's collar, the washing
# machine with a shelf above it for the detergent and the pegs, and a tall cabinet for the
# cleaning things and the spare toilet paper. The sitting room has no desk: its cabinet is the
# bureau (the envelopes, the stapler, the laptop and the chargers), and a basket by the sofa
# holds the grandchildren's toys. The conservatory keeps the house plants, their saucers and
# the indoor watering can, and the binoculars for the birds. The box room is her sewing room
# and the cottage's store: a table for the sewing machine, shelves, a storage box of sewing
# things and the Christmas lights, and a closet for the vacuum cleaner, the ironing board, the
# suitcase and the spare quilt. The potting shed keeps the garden things, the few tools and the
# sports gear: a bench, shelves, a toolbox, hooks and a storage bin. For each object, the places
# where a tidy person would put it away in THIS house, the best first (the medicines may be
# kept in a kitchen drawer or cupboard as well as in the bathroom cabinet; the laptop may be
# left on the coffee table or the sewing table).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as it is on the public ones). At most a third of its object names are
# also in plain2.yaml, plain3.yaml, plain4.yaml, plain5.yaml or plain6.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen diner: [counter, cupboard, drawer, fridge, kitchen sink, oven, dining table, trash can]
  sitting room: [sofa, armchair, coffee table, bookcase, tv stand, cabinet, basket]
  conservatory: [table, armchair, windowsill, shelves]
  cloakroom: [coat rack, shoe rack, shelf, washing machine, cabinet, toilet, sink]
  bedroom: [bed, nightstand, wardrobe, chest of drawers, laundry basket]
  box room: [table, shelves, storage box, closet]
  shower room: [shower, sink, bathroom cabinet, towel rack]
  potting shed: [bench, shelves, toolbox, hook, storage bin]
objects:
  # kitchen things (she eats at the kitchen diner's dining table)
  honey: [kitchen diner/cupboard]
  yogurt: [kitchen diner/fridge]
  cheese: [kitchen diner/fridge]
  tea bag: [kitchen diner/cupboard, kitchen diner/counter]
  teacup: [kitchen diner/cupboard]
  frying pan: [kitchen diner/cupboard, kitchen diner/drawer]
  grater: [kitchen diner/drawer, kitchen diner/cupboard]
  corkscrew: [kitchen diner/drawer]
  place mat: [kitchen diner/drawer, kitchen diner/cupboard, kitchen diner/dining table]
  # sitting room things; its cabinet is the bureau, the grandchildren's toys in the basket
  remote control: [sitting room/coffee table, sitting room/tv stand]
  teddy bear: [sitting room/basket]
  crayon: [sitting room/basket, sitting room/cabinet]
  lego: [sitting room/basket]
  picture frame: [sitting room/bookcase, sitting room/cabinet, bedroom/nightstand]
  envelope: [sitting room/cabinet, kitchen diner/drawer]
  stapler: [sitting room/cabinet, kitchen diner/drawer]
  laptop: [sitting room/cabinet, sitting room/coffee table, box room/table]
  battery charger: [sitting room/cabinet, kitchen diner/drawer]
  # plants and the birds, in the conservatory
  potted plant: [conservatory/windowsill, conservatory/table, conservatory/shelves]
  plant saucer: [conservatory/shelves, conservatory/windowsill, potting shed/shelves]
  watering can: [conservatory/shelves, potting shed/bench, potting shed/shelves]
  flower arrangement: [conservatory/table, kitchen diner/dining table, sitting room/coffee table]
  binoculars: [conservatory/windowsill, conservatory/shelves, conservatory/table]
  # the back door, the laundry and the cleaning things, in the cloakroom
  raincoat: [cloakroom/coat rack]
  boots: [cloakroom/shoe rack]
  umbrella: [cloakroom/coat rack, cloakroom/shoe rack]
  scarf: [cloakroom/coat rack, bedroom/chest of drawers, bedroom/wardrobe]
  keychain: [cloakroom/shelf, cloakroom/coat rack]
  dog collar: [cloakroom/shelf, cloakroom/coat rack]
  laundry detergent: [cloakroom/shelf, cloakroom/cabinet]
  clothespin: [cloakroom/shelf, cloakroom/cabinet]
  toilet tissue: [cloakroom/cabinet, cloakroom/shelf, shower room/bathroom cabinet]
  mop: [cloakroom/cabinet, box room/closet]
  # bedroom things
  pajamas: [bedroom/chest of drawers, bedroom/bed]
  sweater: [bedroom/chest of drawers, bedroom/wardrobe]
  necklace: [bedroom/nightstand, bedroom/chest of drawers]
  spectacles: [bedroom/nightstand, sitting room/coffee table]
  quilt: [bedroom/bed, box room/closet, bedroom/wardrobe]
  # shower room things and the medicines
  shampoo: [shower room/shower, shower room/bathroom cabinet]
  toothbrush: [shower room/sink, shower room/bathroom cabinet]
  hairbrush: [shower room/bathroom cabinet, shower room/sink, bedroom/chest of drawers]
  bath mat: [shower room/towel rack]
  bandage: [shower room/bathroom cabinet, kitchen diner/drawer, kitchen diner/cupboard]
  thermometer: [shower room/bathroom cabinet, kitchen diner/cupboard, kitchen diner/drawer]
  # the sewing room and the store, in the box room
  sewing machine: [box room/table]
  thread: [box room/storage box, box room/table, box room/shelves]
  thimble: [box room/storage box, box room/table]
  tape measure: [box room/storage box, box room/table, potting shed/toolbox]
  string lights: [box room/storage box, box room/closet, box room/shelves]
  vacuum cleaner: [box room/closet, cloakroom/cabinet]
  ironing board: [box room/closet]
  suitcase: [box room/closet, bedroom/wardrobe]
  # garden things, tools and sports gear, in the potting shed
  flowerpot: [potting shed/shelves, potting shed/bench]
  heavy duty gloves: [potting shed/bench, potting shed/shelves, potting shed/hook]
  shears: [potting shed/hook, potting shed/shelves, potting shed/toolbox]
  shovel: [potting shed/hook]
  handsaw: [potting shed/hook, potting shed/toolbox]
  screwdriver: [potting shed/toolbox]
  tennis racket: [potting shed/storage bin, box room/closet]
  frisbee: [potting shed/storage bin]

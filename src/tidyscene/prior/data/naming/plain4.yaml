# Naming check set, a fourth plain-English house: ordinary lower-case words as a person would
# type them (`wooden spoon`, `cell phone`, `ironing board`; receptacles `counter`, `fridge`,
# `windowsill`, `console table`), every one a name of a public vocabulary (LVIS and HSSD names
# in words, ScanNet200 labels, Objects365 names lower-cased, Housekeep's train objects in
# words). HELD OUT: written and committed before any judge ran on it, to be measured once per
# candidate, never used to choose one.
#
# What it is: a six-room city flat (kitchen, living room, bedroom, nursery, bathroom, hallway)
# with no dining room, study, utility room, laundry room, storage room or garage, so the things
# of those rooms live elsewhere. The flat's table is the kitchen table. The living room holds
# the flat's only desk, a work corner by the window, where the paper things, the headset and the
# hard drive are kept, and a windowsill for the plants. The nursery is a five-year-old's room:
# a bed, a chest of drawers, a bookshelf and the toy basket, and no desk. The washing machine
# stands in the bathroom, with the laundry basket beside it and a shelf above it for the
# detergent. The hallway is the flat's store: the coat closet (coats, hats, bags, the ironing
# board), a storage cabinet for the cleaning things, the few tools, the stepladder and the
# sports gear, a shoe rack, and a console table by the door for the keys and the dog's
# collar. For each object, the places where a tidy person would put it away in THIS flat (worn
# clothes may go into the laundry basket; small tools and scissors into the kitchen drawer).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as it is on the public ones). At most a third of its object names are
# also in plain2.yaml, and at most a third in plain3.yaml.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [counter, fridge, cupboard, drawer, sink, stove, dish rack, kitchen table, trash can]
  living room: [sofa, armchair, coffee table, tv stand, bookcase, desk, windowsill]
  bedroom: [bed, nightstand, dresser, wardrobe]
  nursery: [bed, chest of drawers, bookshelf, basket]
  bathroom: [toilet, sink, bathtub, bathroom cabinet, towel rack, washing machine, laundry basket, shelf]
  hallway: [closet, cabinet, shoe rack, console table]
objects:
  # kitchen things
  cereal: [kitchen/cupboard]
  orange juice: [kitchen/fridge]
  jam: [kitchen/fridge, kitchen/cupboard]
  bowl: [kitchen/cupboard, kitchen/dish rack]
  wooden spoon: [kitchen/drawer, kitchen/counter]
  colander: [kitchen/cupboard]
  wok: [kitchen/cupboard, kitchen/stove]
  can opener: [kitchen/drawer]
  toaster: [kitchen/counter]
  salt shaker: [kitchen/cupboard, kitchen/counter, kitchen/kitchen table]
  scrubbing brush: [kitchen/sink, kitchen/cupboard]
  # living room things, and the work corner (the flat's only desk)
  potted plant: [living room/windowsill]
  candle holder: [living room/coffee table, living room/bookcase, kitchen/kitchen table]
  board game: [living room/bookcase, living room/tv stand, nursery/bookshelf]
  joystick: [living room/tv stand, living room/coffee table]
  headset: [living room/desk]
  hard drive: [living room/desk]
  folder: [living room/desk, living room/bookcase]
  notepad: [living room/desk]
  scissors: [living room/desk, kitchen/drawer]
  cell phone: [living room/desk, living room/coffee table, bedroom/nightstand]
  # bedroom things
  quilt: [bedroom/bed, nursery/bed, bedroom/wardrobe]
  bathrobe: [bedroom/wardrobe, bathroom/towel rack]
  necklace: [bedroom/dresser, bedroom/nightstand]
  blouse: [bedroom/wardrobe, bedroom/dresser, bathroom/laundry basket]
  trousers: [bedroom/wardrobe, bedroom/dresser, bathroom/laundry basket]
  lipstick: [bedroom/dresser, bathroom/bathroom cabinet]
  # the nursery's toys (no desk there)
  rag doll: [nursery/bed, nursery/basket, nursery/bookshelf]
  action figure: [nursery/basket, nursery/bookshelf]
  puppet: [nursery/basket, nursery/bookshelf]
  piggy bank: [nursery/bookshelf, nursery/chest of drawers]
  comic book: [nursery/bookshelf, living room/bookcase]
  # bathroom things and medicine
  hand towel: [bathroom/towel rack, bathroom/bathroom cabinet]
  soap dispenser: [bathroom/sink, kitchen/sink]
  shower cap: [bathroom/bathroom cabinet, bathroom/bathtub]
  nailfile: [bathroom/bathroom cabinet, bedroom/dresser]
  thermometer: [bathroom/bathroom cabinet]
  bandage: [bathroom/bathroom cabinet]
  inhaler: [bathroom/bathroom cabinet, bedroom/nightstand]
  # laundry things (the washing machine is the bathroom's; the ironing board the closet's)
  laundry detergent: [bathroom/shelf, bathroom/washing machine]
  hanger: [bedroom/wardrobe, hallway/closet]
  ironing board: [hallway/closet, hallway/cabinet]
  # cleaning things (the hallway's storage cabinet)
  vacuum cleaner: [hallway/cabinet, hallway/closet]
  bucket: [hallway/cabinet, hallway/closet]
  cleaning products: [hallway/cabinet, kitchen/cupboard]
  # things kept by the door, and the dog's things
  coat: [hallway/closet]
  beanie: [hallway/closet, bedroom/wardrobe]
  sandals: [hallway/shoe rack, bedroom/wardrobe]
  keychain: [hallway/console table]
  shopping bag: [hallway/closet, kitchen/cupboard, kitchen/drawer]
  umbrella: [hallway/closet]
  dog collar: [hallway/console table, hallway/closet]
  pet food supplement: [kitchen/cupboard]
  # tools (no garage: the hallway's storage cabinet, small ones in the kitchen drawer)
  pliers: [hallway/cabinet, kitchen/drawer]
  electric drill: [hallway/cabinet]
  stepladder: [hallway/cabinet, hallway/closet]
  # sports gear (the hallway's storage cabinet; the child's balls in the toy basket too)
  frisbee: [hallway/cabinet, nursery/basket]
  ice skate: [hallway/cabinet, hallway/closet]
  volleyball: [hallway/cabinet, nursery/basket]

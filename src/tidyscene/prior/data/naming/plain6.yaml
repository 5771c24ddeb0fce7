# Naming check set, a sixth plain-English house: ordinary lower-case words as a person would
# type them (`salt shaker`, `dental floss`, `garden hose`; receptacles `kitchen counter`,
# `filing cabinet`, `laundry hamper`, `console table`), every one a name of a public vocabulary
# (LVIS and HSSD names in words, ScanNet200 labels, Objects365 names lower-cased, Housekeep's
# train objects in words). HELD OUT: written and committed before any judge ran on it, to be
# measured once per candidate, never used to choose one.
#
# What it is: a two-storey semi-detached house of nine rooms, a couple's whose children have
# grown up and left. Downstairs a hall, a living room, a kitchen, a study and a utility room
# behind the kitchen, with the garage joined on; upstairs a landing, the bedroom and the
# bathroom. It has no dining room, kids room, laundry room, storage room or garden shed, so the
# things of those rooms live elsewhere. The couple eat at the kitchen table. The old children's
# room is now the study, with the house's only desk, a bookshelf and a filing cabinet for the
# papers. The front door opens into the hall: a coat rack, a shoe rack, a console table for the
# keys and the dog's collar, and the closet under the stairs for the vacuum cleaner and the
# umbrellas. The utility room has the washing machine and the dryer, shelves, and a tall cabinet
# for the cleaning things. The upstairs landing has the linen cupboard (the towels, the spare
# bedding and the spare toilet paper) and a bookcase. A visiting nephew's toys are kept in a
# storage box in the living room. The garage, with no shed, keeps the tools, the garden things
# and the sports gear: shelves, a toolbox, a pegboard and a storage bin. For each object, the
# places where a tidy person would put it away in THIS house, the best first (worn clothes may
# go into the laundry hamper; the medicines may be kept in a kitchen cupboard as well as in the
# bathroom cabinet).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (an everyday word may
# be on those lists too, as it is on the public ones). At most a third of its object names are
# also in plain2.yaml, plain3.yaml, plain4.yaml or plain5.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen counter, cupboard, drawer, fridge, kitchen sink, oven, dishwasher, kitchen table]
  living room: [sofa, armchair, coffee table, tv stand, bookcase, cabinet, windowsill, storage box]
  study: [desk, bookshelf, filing cabinet]
  bedroom: [bed, nightstand, wardrobe, chest of drawers, laundry hamper]
  bathroom: [sink, bathroom cabinet, bathtub, towel rack, toilet]
  landing: [cupboard, bookcase]
  hall: [coat rack, shoe rack, console table, closet]
  utility room: [washing machine, dryer, shelves, cabinet]
  garage: [shelves, toolbox, pegboard, storage bin]
objects:
  # kitchen things (the family eats at the kitchen table)
  cereal: [kitchen/cupboard]
  olive oil: [kitchen/cupboard, kitchen/kitchen counter]
  hummus: [kitchen/fridge]
  colander: [kitchen/cupboard]
  tongs: [kitchen/drawer]
  toaster: [kitchen/kitchen counter]
  salt shaker: [kitchen/cupboard, kitchen/kitchen table, kitchen/kitchen counter]
  rolling pin: [kitchen/drawer, kitchen/cupboard]
  # living room things, the nephew's toys in the storage box
  remote control: [living room/coffee table, living room/tv stand]
  board game: [living room/cabinet, living room/bookcase]
  cushion: [living room/sofa, living room/armchair]
  potted plant: [living room/windowsill]
  magazine: [living room/coffee table, living room/bookcase]
  lego: [living room/storage box]
  stuffed animal: [living room/storage box]
  # the study's desk (the house's only desk), bookshelf and filing cabinet
  stapler: [study/desk]
  checkbook: [study/filing cabinet, study/desk]
  binder: [study/bookshelf, study/filing cabinet, study/desk]
  passport: [study/filing cabinet, study/desk]
  marker: [study/desk]
  laptop: [study/desk]
  headphones: [study/desk, bedroom/nightstand]
  # bedroom things
  nightshirt: [bedroom/chest of drawers, bedroom/bed]
  necktie: [bedroom/wardrobe, bedroom/chest of drawers]
  sock: [bedroom/chest of drawers, bedroom/laundry hamper]
  alarm clock: [bedroom/nightstand]
  spectacles: [bedroom/nightstand, study/desk]
  necklace: [bedroom/chest of drawers, bedroom/nightstand]
  # bathroom things and medicines
  toothpaste: [bathroom/sink, bathroom/bathroom cabinet]
  shampoo: [bathroom/bathtub, bathroom/bathroom cabinet]
  lip balm: [bathroom/bathroom cabinet, bedroom/nightstand]
  dental floss: [bathroom/bathroom cabinet, bathroom/sink]
  medicine: [bathroom/bathroom cabinet, kitchen/cupboard]
  thermometer: [bathroom/bathroom cabinet, kitchen/cupboard]
  toilet paper: [bathroom/bathroom cabinet, landing/cupboard, bathroom/toilet]
  # linen (the landing's linen cupboard) and the landing's bookcase
  bath towel: [landing/cupboard, bathroom/towel rack]
  hand towel: [bathroom/towel rack, landing/cupboard]
  pillow: [bedroom/bed, landing/cupboard]
  blanket: [landing/cupboard, bedroom/bed, living room/sofa]
  book: [living room/bookcase, landing/bookcase, study/bookshelf, bedroom/nightstand]
  # the hall: the front door, and the closet under the stairs
  umbrella: [hall/closet, hall/coat rack]
  parka: [hall/coat rack, hall/closet]
  sneakers: [hall/shoe rack]
  keychain: [hall/console table]
  dog collar: [hall/coat rack, hall/console table]
  vacuum cleaner: [hall/closet, utility room/cabinet]
  baseball cap: [hall/coat rack, hall/closet, bedroom/wardrobe]
  # laundry and cleaning things (the utility room)
  detergent: [utility room/shelves, utility room/cabinet, utility room/washing machine]
  clothespin: [utility room/shelves, utility room/cabinet]
  broom: [utility room/cabinet, hall/closet]
  bucket: [utility room/cabinet, utility room/shelves]
  spray bottle: [utility room/cabinet, utility room/shelves]
  light bulb: [utility room/shelves, utility room/cabinet, garage/shelves]
  # tools, garden things and sports gear (the garage)
  hammer: [garage/toolbox, garage/pegboard]
  tape measure: [garage/toolbox, garage/pegboard]
  electric drill: [garage/shelves, garage/toolbox]
  watering can: [garage/shelves, utility room/shelves]
  garden hose: [garage/shelves, garage/pegboard]
  skateboard: [garage/shelves, garage/storage bin, hall/closet]

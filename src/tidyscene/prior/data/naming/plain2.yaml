# Naming check set, a second plain-English house: ordinary lower-case words as a person would
# type them (`alarm clock`, `hair dryer`, `paper towel`; receptacles `kitchen counter`,
# `bookshelf`, `nightstand`, `shoe rack`), every one a name of a public vocabulary (LVIS and
# HSSD names in words, ScanNet200 labels, Objects365 names lower-cased). HELD OUT: written and
# committed before any judge ran on it, to be measured once per candidate, never used to choose
# one.
#
# What it is: a six-room flat (kitchen, living room, bedroom, kids room, bathroom, hallway): no
# dining room, home office, laundry room, garage or storage room. The washing machine stands in
# the kitchen, which has the flat's table; the hallway has a coat rack, a shoe rack and a closet
# that holds the cleaning things, the spare towels and bulbs and a toolbox; the only desk is the
# kids' room's, where the child's school things are kept. For each object, the places where a
# tidy person would put it away in THIS flat.
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (lvis.yaml, hssd.yaml
# and housekeep.yaml with their underscores written as spaces, scannet200.yaml, objects365.yaml
# lower-cased), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (everyday words such
# as `mug` are on those lists too, as on the public ones).
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen counter, refrigerator, kitchen cabinet, drawer, sink, stove, dish rack, kitchen table, washing machine, trash can]
  living room: [sofa, armchair, coffee table, side table, tv stand, bookshelf]
  bedroom: [bed, nightstand, dresser, wardrobe, laundry hamper]
  kids room: [bed, desk, shelf, storage bin, dresser]
  bathroom: [toilet, sink, bathtub, bathroom cabinet, towel rack]
  hallway: [coat rack, shoe rack, closet, toolbox]
objects:
  # kitchen things
  milk: [kitchen/refrigerator]
  egg: [kitchen/refrigerator]
  cheese: [kitchen/refrigerator]
  banana: [kitchen/kitchen counter, kitchen/kitchen table]
  mug: [kitchen/kitchen cabinet, kitchen/dish rack]
  plate: [kitchen/kitchen cabinet, kitchen/dish rack]
  fork: [kitchen/drawer]
  knife: [kitchen/drawer, kitchen/kitchen counter]
  frying pan: [kitchen/kitchen cabinet, kitchen/stove]
  chopping board: [kitchen/kitchen counter, kitchen/kitchen cabinet]
  sponge: [kitchen/sink]
  paper towel: [kitchen/kitchen counter, kitchen/kitchen cabinet]
  laundry detergent: [kitchen/washing machine, kitchen/kitchen cabinet]
  # living room things
  remote control: [living room/coffee table, living room/tv stand, living room/side table, living room/sofa]
  magazine: [living room/coffee table, living room/bookshelf, living room/side table]
  book: [living room/bookshelf, bedroom/nightstand, kids room/shelf]
  candle: [living room/coffee table, living room/side table, living room/bookshelf]
  cushion: [living room/sofa, living room/armchair]
  blanket: [living room/sofa, bedroom/bed, bedroom/wardrobe]
  headphones: [living room/tv stand, bedroom/nightstand, kids room/desk]
  # bedroom things
  alarm clock: [bedroom/nightstand, bedroom/dresser]
  watch: [bedroom/nightstand, bedroom/dresser]
  sunglasses: [bedroom/dresser, bedroom/nightstand]
  perfume: [bedroom/dresser, bathroom/bathroom cabinet]
  sweater: [bedroom/dresser, bedroom/wardrobe]
  necktie: [bedroom/wardrobe, bedroom/dresser]
  handbag: [bedroom/wardrobe, hallway/coat rack, hallway/closet]
  sock: [bedroom/dresser, bedroom/laundry hamper, kids room/dresser]
  # kids' room things: toys and school things (the only desk)
  teddy bear: [kids room/bed, kids room/shelf, kids room/storage bin]
  doll: [kids room/storage bin, kids room/shelf]
  soccer ball: [kids room/storage bin, hallway/closet]
  crayon: [kids room/desk, kids room/storage bin]
  pencil: [kids room/desk]
  eraser: [kids room/desk]
  notebook: [kids room/desk, kids room/shelf]
  pencil case: [kids room/desk]
  backpack: [hallway/coat rack, hallway/closet]
  # bathroom things
  toothbrush: [bathroom/sink, bathroom/bathroom cabinet]
  toothpaste: [bathroom/sink, bathroom/bathroom cabinet]
  shampoo: [bathroom/bathtub, bathroom/bathroom cabinet]
  hair dryer: [bathroom/bathroom cabinet, bedroom/dresser]
  towel: [bathroom/towel rack, bathroom/bathroom cabinet, hallway/closet]
  toilet paper: [bathroom/toilet, bathroom/bathroom cabinet]
  soap: [bathroom/sink, bathroom/bathtub, bathroom/bathroom cabinet]
  comb: [bathroom/bathroom cabinet, bathroom/sink, bedroom/dresser]
  # things kept by the door
  umbrella: [hallway/coat rack, hallway/shoe rack, hallway/closet]
  jacket: [hallway/coat rack, hallway/closet, bedroom/wardrobe]
  scarf: [hallway/coat rack, hallway/closet, bedroom/wardrobe]
  boot: [hallway/shoe rack, hallway/closet]
  sneakers: [hallway/shoe rack, hallway/closet]
  # cleaning things, tools and stores (no garage or utility room: the hallway closet)
  vacuum cleaner: [hallway/closet]
  broom: [hallway/closet]
  mop: [hallway/closet]
  hammer: [hallway/toolbox]
  screwdriver: [hallway/toolbox, kitchen/drawer]
  tape measure: [hallway/toolbox, kitchen/drawer]
  flashlight: [kitchen/drawer, hallway/closet, hallway/toolbox, bedroom/nightstand]
  lightbulb: [hallway/closet, kitchen/kitchen cabinet]

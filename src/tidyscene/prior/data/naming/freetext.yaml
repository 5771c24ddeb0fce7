# Naming check set, LVIS-style free text (open-vocabulary detector names, as ConceptGraphs or
# HOV-SG graphs carry them).
#
# What it is: one flat (kitchen, living room, bedroom, bathroom, hallway: no dining room, home
# office, laundry, garage or child's room; the only desk is in the bedroom), receptacles and
# objects named in words the way an LVIS-vocabulary detector names them (some with LVIS's
# sense in brackets), and for each object the places where a tidy person would put it away in
# THIS flat (`tidyscene prior check --set freetext`).
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; object names from the LVIS v1 category list
# (prior/data/vocabularies/lvis.yaml), places from commonsense only, no benchmark's
# annotations, object lists or votes. It steers nothing: it is reported once per shipped prior.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen counter, refrigerator, cupboard, drawer, kitchen sink, stove, microwave oven, dishwasher, trash can, kitchen table, shelf]
  living room: [sofa, armchair, coffee table, television stand, bookcase, end table, cabinet]
  bedroom: [bed, nightstand, chest of drawers, wardrobe, desk, office chair, clothes hamper, shelf]
  bathroom: [toilet, sink, bathtub, towel rack, medicine cabinet, trash can]
  hallway: [coatrack, shoe rack, console table]
objects:
  alarm clock: [bedroom/nightstand, bedroom/desk, bedroom/chest of drawers]
  stapler (stapling machine): [bedroom/desk]
  pencil: [bedroom/desk]
  pen: [bedroom/desk]
  marker: [bedroom/desk]
  scissors: [bedroom/desk, kitchen/drawer]
  envelope: [bedroom/desk, hallway/console table]
  notebook: [bedroom/desk, bedroom/nightstand, bedroom/shelf, living room/bookcase]
  calculator: [bedroom/desk]
  laptop computer: [bedroom/desk, living room/coffee table]
  computer keyboard: [bedroom/desk]
  mouse (computer equipment): [bedroom/desk]
  headset: [bedroom/desk, bedroom/nightstand]
  book: [living room/bookcase, bedroom/nightstand, bedroom/shelf, living room/coffee table, living room/end table, bedroom/desk]
  magazine: [living room/coffee table, living room/end table, living room/bookcase]
  remote control: [living room/coffee table, living room/television stand, living room/end table, living room/sofa]
  candle: [living room/coffee table, living room/end table, living room/bookcase, living room/cabinet, bedroom/nightstand, kitchen/kitchen table]
  pillow: [bedroom/bed, living room/sofa, living room/armchair]
  blanket: [bedroom/bed, living room/sofa, bedroom/wardrobe, living room/armchair]
  teddy bear: [bedroom/bed, bedroom/shelf, bedroom/chest of drawers]
  slipper (footwear): [hallway/shoe rack, bedroom/wardrobe]
  sock: [bedroom/chest of drawers, bedroom/wardrobe, bedroom/clothes hamper]
  shoe: [hallway/shoe rack, bedroom/wardrobe]
  umbrella: [hallway/coatrack, hallway/shoe rack, hallway/console table]
  key: [hallway/console table, hallway/coatrack]
  wallet: [hallway/console table, bedroom/nightstand, bedroom/chest of drawers, bedroom/desk]
  handbag: [hallway/coatrack, bedroom/wardrobe, hallway/console table]
  backpack: [hallway/coatrack, bedroom/wardrobe, bedroom/desk]
  coat: [hallway/coatrack, bedroom/wardrobe]
  toothbrush: [bathroom/sink, bathroom/medicine cabinet]
  toothpaste: [bathroom/sink, bathroom/medicine cabinet]
  shampoo: [bathroom/bathtub, bathroom/medicine cabinet]
  hair dryer: [bathroom/medicine cabinet, bedroom/chest of drawers]
  bath towel: [bathroom/towel rack, bedroom/wardrobe]
  soap: [bathroom/sink, bathroom/bathtub, bathroom/medicine cabinet]
  toilet tissue: [bathroom/toilet, bathroom/medicine cabinet]
  frying pan: [kitchen/stove, kitchen/cupboard, kitchen/drawer]
  saucepan: [kitchen/stove, kitchen/cupboard, kitchen/drawer]
  spatula: [kitchen/drawer, kitchen/cupboard, kitchen/kitchen counter]
  ladle: [kitchen/drawer, kitchen/cupboard, kitchen/kitchen counter]
  fork: [kitchen/drawer, kitchen/dishwasher]
  soupspoon: [kitchen/drawer, kitchen/dishwasher]
  mug: [kitchen/cupboard, kitchen/shelf, kitchen/dishwasher]
  wineglass: [kitchen/cupboard, kitchen/shelf, living room/cabinet]
  teapot: [kitchen/cupboard, kitchen/kitchen counter, kitchen/shelf]
  chopping board: [kitchen/kitchen counter, kitchen/cupboard, kitchen/drawer]
  milk: [kitchen/refrigerator]
  yogurt: [kitchen/refrigerator]
  butter: [kitchen/refrigerator]
  banana: [kitchen/kitchen counter, kitchen/kitchen table]
  bread: [kitchen/kitchen counter, kitchen/cupboard]
  honey: [kitchen/cupboard, kitchen/shelf, kitchen/kitchen counter]
  ketchup: [kitchen/refrigerator, kitchen/cupboard]
  sponge: [kitchen/kitchen sink, kitchen/kitchen counter, kitchen/cupboard]
  dishwasher detergent: [kitchen/cupboard, kitchen/kitchen sink, kitchen/dishwasher]

# Naming check set, a second house in mixed conventions: AI2-THOR / ProcTHOR CamelCase types
# beside open-vocabulary free text (LVIS names in words, as ConceptGraphs or HOV-SG graphs carry
# them, some with LVIS's sense in brackets), ScanNet200 labels, HSSD names in words and
# Objects365's Title Case names (`Pen/Pencil`, `Extention Cord`, spelled as upstream), in one
# graph, room names mixed too. HELD OUT: written and committed before any judge ran on it, to be
# measured once per candidate, never used to choose one.
#
# What it is: a five-room flat (Kitchen, living room, Bedroom, bathroom, home office): no
# hallway, garage, laundry room, storage room, pantry, dining room or child's room. The front
# door opens into the living room, whose entry corner has a coat rack and a shoe rack; the
# washing machine stands in the bathroom; the home office doubles as the box room (a toolbox, a
# storage bin, a shelving unit); the kitchen has an eating table and the flat's only tall
# cupboard (its `Cabinet`). For each object, the places where a tidy person would put it away
# in THIS flat.
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; every object and receptacle name from the public lists in
# prior/data/vocabularies/ (ai2thor.yaml, lvis.yaml, scannet200.yaml, hssd.yaml,
# objects365.yaml; LVIS's and HSSD's underscores written as spaces), places from commonsense
# only, nothing from any benchmark's annotations, object lists or votes, and no object taken
# from Housekeep's val or test lists.
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, Cabinet, Drawer, Sink, StoveBurner, Microwave, dishwasher, dish rack, DiningTable, GarbageCan]
  living room: [couch, ArmChair, coffee table, end table, TVStand, bookshelf, basket, coat rack, shoe rack]
  Bedroom: [Bed, nightstand, Dresser, wardrobe, LaundryHamper, Shelf]
  bathroom: [Toilet, Sink, Bathtub, bathroom cabinet, towel rack, washing machine, trash can]
  home office: [Desk, file cabinet, ShelvingUnit, storage bin, toolbox]
objects:
  # kitchen things
  Apple: [Kitchen/CounterTop, Kitchen/Fridge, Kitchen/DiningTable]
  Egg: [Kitchen/Fridge]
  Tomato: [Kitchen/Fridge, Kitchen/CounterTop]
  Cheese: [Kitchen/Fridge]
  butter: [Kitchen/Fridge]
  orange juice: [Kitchen/Fridge]
  honey: [Kitchen/Cabinet, Kitchen/CounterTop]
  Bread: [Kitchen/CounterTop, Kitchen/Cabinet]
  Bowl: [Kitchen/Cabinet, Kitchen/dish rack, Kitchen/dishwasher]
  Cup: [Kitchen/Cabinet, Kitchen/dish rack, Kitchen/dishwasher]
  wineglass: [Kitchen/Cabinet, Kitchen/dish rack]
  Spoon: [Kitchen/Drawer]
  Knife: [Kitchen/Drawer, Kitchen/CounterTop]
  Spatula: [Kitchen/Drawer, Kitchen/CounterTop]
  Pot: [Kitchen/Cabinet, Kitchen/StoveBurner]
  frying pan: [Kitchen/Cabinet, Kitchen/StoveBurner]
  Cutting/chopping Board: [Kitchen/CounterTop, Kitchen/Cabinet]
  PepperShaker: [Kitchen/CounterTop, Kitchen/Cabinet, Kitchen/DiningTable]
  can opener: [Kitchen/Drawer]
  DishSponge: [Kitchen/Sink]
  dishrag: [Kitchen/Sink, Kitchen/Drawer]
  dishwasher detergent: [Kitchen/Cabinet]
  PaperTowel: [Kitchen/CounterTop, Kitchen/Cabinet]
  AluminumFoil: [Kitchen/Drawer, Kitchen/Cabinet]
  WineBottle: [Kitchen/Fridge, Kitchen/Cabinet, Kitchen/CounterTop]
  # living room things
  RemoteControl: [living room/coffee table, living room/TVStand, living room/end table, living room/couch]
  Newspaper: [living room/coffee table, living room/basket, living room/end table, living room/bookshelf]
  Book: [living room/bookshelf, Bedroom/nightstand, Bedroom/Shelf, home office/ShelvingUnit, home office/Desk, living room/coffee table]
  Vase: [living room/bookshelf, living room/coffee table, living room/end table, living room/TVStand, Kitchen/DiningTable]
  Candle: [living room/coffee table, living room/end table, living room/bookshelf, living room/TVStand, Kitchen/DiningTable]
  Game board: [living room/bookshelf, living room/TVStand, living room/basket, home office/ShelvingUnit]
  gaming console: [living room/TVStand]
  cushion: [living room/couch, living room/ArmChair, Bedroom/Bed]
  blanket: [living room/couch, Bedroom/Bed, Bedroom/wardrobe, living room/basket]
  Pillow: [Bedroom/Bed, living room/couch, living room/ArmChair]
  headphones: [home office/Desk, Bedroom/nightstand, living room/TVStand]
  # things kept by the front door (no hallway: the living room's entry corner)
  KeyChain: [living room/coat rack, living room/end table, Bedroom/Dresser, Bedroom/nightstand]
  Boots: [living room/shoe rack, Bedroom/wardrobe]
  Sneakers: [living room/shoe rack, Bedroom/wardrobe]
  Slippers: [living room/shoe rack, Bedroom/wardrobe]
  umbrella: [living room/coat rack, living room/shoe rack, Bedroom/wardrobe]
  jacket: [living room/coat rack, Bedroom/wardrobe]
  hat: [living room/coat rack, Bedroom/wardrobe, Bedroom/Shelf, Bedroom/Dresser]
  scarf: [living room/coat rack, Bedroom/wardrobe, Bedroom/Dresser]
  Gloves: [living room/coat rack, Bedroom/Dresser, Bedroom/wardrobe]
  backpack: [living room/coat rack, Bedroom/wardrobe, home office/Desk]
  Handbag/Satchel: [living room/coat rack, Bedroom/wardrobe, Bedroom/Dresser]
  # bedroom things
  AlarmClock: [Bedroom/nightstand, Bedroom/Dresser]
  Watch: [Bedroom/nightstand, Bedroom/Dresser]
  jewelry: [Bedroom/Dresser, Bedroom/nightstand]
  sunglasses: [Bedroom/Dresser, Bedroom/nightstand]
  pajamas: [Bedroom/Dresser, Bedroom/Bed, Bedroom/wardrobe]
  sock: [Bedroom/Dresser, Bedroom/LaundryHamper]
  sweater: [Bedroom/Dresser, Bedroom/wardrobe]
  necktie: [Bedroom/wardrobe, Bedroom/Dresser]
  coat hanger: [Bedroom/wardrobe]
  clothes: [Bedroom/Dresser, Bedroom/wardrobe, Bedroom/LaundryHamper]
  TeddyBear: [Bedroom/Bed, Bedroom/Shelf]
  CellPhone: [Bedroom/nightstand, home office/Desk, living room/end table, living room/coffee table]
  suitcase: [Bedroom/wardrobe]
  # bathroom things
  toothbrush: [bathroom/Sink, bathroom/bathroom cabinet]
  toothpaste: [bathroom/Sink, bathroom/bathroom cabinet]
  shampoo: [bathroom/Bathtub, bathroom/bathroom cabinet]
  SoapBar: [bathroom/Sink, bathroom/Bathtub, bathroom/bathroom cabinet]
  ToiletPaper: [bathroom/Toilet, bathroom/bathroom cabinet]
  Towel: [bathroom/towel rack, bathroom/bathroom cabinet]
  HandTowel: [bathroom/towel rack, bathroom/Sink, bathroom/bathroom cabinet]
  hair dryer: [bathroom/bathroom cabinet, Bedroom/Dresser]
  hairbrush: [bathroom/bathroom cabinet, bathroom/Sink, Bedroom/Dresser]
  shaver (electric): [bathroom/bathroom cabinet, bathroom/Sink]
  Plunger: [bathroom/Toilet, bathroom/bathroom cabinet]
  ScrubBrush: [bathroom/Toilet, bathroom/bathroom cabinet]
  laundry detergent: [bathroom/washing machine, bathroom/bathroom cabinet]
  # cleaning things (no utility room or hall closet: the kitchen's tall cupboard)
  broom: [Kitchen/Cabinet]
  mop: [Kitchen/Cabinet]
  dustpan: [Kitchen/Cabinet]
  bucket: [Kitchen/Cabinet, bathroom/bathroom cabinet]
  VacuumCleaner: [Kitchen/Cabinet, Bedroom/wardrobe]
  SprayBottle: [Kitchen/Cabinet, bathroom/bathroom cabinet]
  Cleaning Products: [Kitchen/Cabinet, bathroom/bathroom cabinet]
  iron (for clothing): [Bedroom/wardrobe, Kitchen/Cabinet, home office/ShelvingUnit]
  # desk things
  Laptop: [home office/Desk]
  Pen/Pencil: [home office/Desk]
  stapler (stapling machine): [home office/Desk]
  notebook: [home office/Desk, home office/ShelvingUnit]
  folder: [home office/Desk, home office/file cabinet, home office/ShelvingUnit]
  paper: [home office/Desk, home office/file cabinet, home office/ShelvingUnit]
  calculator: [home office/Desk]
  mouse: [home office/Desk]
  scissors: [home office/Desk, Kitchen/Drawer]
  Tape: [home office/Desk, Kitchen/Drawer, home office/toolbox]
  envelope: [home office/Desk, home office/file cabinet]
  # tools and stores (no garage or storage room: the home office's toolbox, bin and shelves)
  hammer: [home office/toolbox, home office/ShelvingUnit, home office/storage bin]
  screwdriver: [home office/toolbox, Kitchen/Drawer]
  wrench: [home office/toolbox]
  Pliers: [home office/toolbox, Kitchen/Drawer]
  Electric Drill: [home office/toolbox, home office/ShelvingUnit, home office/storage bin]
  tape measure: [home office/toolbox, Kitchen/Drawer, home office/Desk]
  duct tape: [home office/toolbox, Kitchen/Drawer]
  flashlight: [Kitchen/Drawer, home office/toolbox, Bedroom/nightstand, home office/ShelvingUnit]
  battery: [Kitchen/Drawer, home office/Desk, home office/toolbox, home office/storage bin, home office/ShelvingUnit]
  lightbulb: [Kitchen/Cabinet, home office/ShelvingUnit, home office/storage bin]
  Extention Cord: [home office/storage bin, home office/Desk, home office/toolbox, home office/ShelvingUnit, Kitchen/Drawer]
  battery charger: [home office/Desk, Bedroom/nightstand, Kitchen/Drawer]
  # sports things (no garage)
  BaseballBat: [home office/storage bin, Bedroom/wardrobe, home office/ShelvingUnit]
  BasketBall: [home office/storage bin, Bedroom/wardrobe, home office/ShelvingUnit]
  TennisRacket: [home office/storage bin, Bedroom/wardrobe, home office/ShelvingUnit]
  Dumbbell: [home office/storage bin, home office/ShelvingUnit]

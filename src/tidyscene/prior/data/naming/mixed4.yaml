# Naming check set, a fourth house in mixed conventions, named the way a merged scene graph
# names things: AI2-THOR / ProcTHOR CamelCase types (`SideTable`, `CounterTop`, `ShelvingUnit`,
# `HandTowelHolder`, `TableTopDecor`) beside Housekeep / HSSD / LVIS snake_case
# (`bottom_cabinet`, `washer_dryer`, `pet_food_supplement`, `first-aid_kit`) and free text as
# open-vocabulary detectors give it: LVIS and ScanNet200 names in words, LVIS's senses in
# brackets (`file (tool)`, `flip-flop (sandal)`), Objects365 names as published
# (`Wallet/Purse`, `Tape Measur/ Ruler`), in one graph, room names mixed too. HELD OUT: written
# and committed before any judge ran on it, to be measured once per candidate, never used to
# choose one.
#
# What it is: a seven-room house (Kitchen, LivingRoom, master_bedroom, kids_room, bathroom,
# home office, Hallway): no garage, laundry room, utility room, dining room, pantry or storage
# room. The family eats at the kitchen table; the kitchen has upper and lower cabinets, a dish
# rack (no dishwasher) and a recycling bin. The `SideTable` of the master bedroom is its
# nightstand, the living room has one beside the sofa. The entry hallway is the mudroom and
# the utility space: a coat rack, a shoe rack and a console table for keys and mail by the
# door, and the hall closet, which holds the stacked washer-dryer with a shelf above it for the
# laundry things, the cleaning things, the vacuum, the stepladder, the ironing board, the
# toolbox and the sports gear. The home office has the house's only desk, a file cabinet, a
# bookshelf and a small safe; the child's toys are kept in the kids' room's storage bin and
# shelving unit; the family has a dog. For each object, the places where a tidy person would
# put it away in THIS house (clean dishes may go to the dish rack, worn clothes to the hamper).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (ai2thor.yaml,
# lvis.yaml, hssd.yaml, housekeep.yaml's train objects and receptacles, scannet200.yaml and
# objects365.yaml; ScanNet's and LVIS's words written with spaces or underscores, as a merged
# graph would), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists (everyday words such
# as `plate` are on those lists too, as on the public ones). At most a third of its object
# names are also in mixed.yaml, mixed2.yaml or mixed3.yaml (each).
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, top_cabinet, bottom_cabinet, Drawer, Sink, cooktop, dish rack, kitchen_table, GarbageCan, recycling bin]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, SideTable, TVStand, bookcase, windowsill]
  master_bedroom: [Bed, SideTable, Dresser, wardrobe, LaundryHamper]
  kids_room: [bunk_bed, chest_of_drawers, ShelvingUnit, storage bin]
  bathroom: [Toilet, washbasin, bathroom cabinet, Bathtub, towel_rack, HandTowelHolder, toilet_paper_holder]
  home office: [Desk, file_cabinet, bookshelf, Safe]
  Hallway: [coatrack, shoe_rack, console_table, closet, washer_dryer, Shelf, toolbox]
objects:
  # kitchen things
  Egg: [Kitchen/Fridge]
  mustard_bottle: [Kitchen/Fridge, Kitchen/top_cabinet]
  cracker_box: [Kitchen/top_cabinet, Kitchen/bottom_cabinet]
  Plate: [Kitchen/top_cabinet, Kitchen/dish rack]
  Mug: [Kitchen/top_cabinet, Kitchen/dish rack]
  peeler (tool for fruit and vegetables): [Kitchen/Drawer]
  saucepan: [Kitchen/bottom_cabinet, Kitchen/cooktop]
  Toaster: [Kitchen/CounterTop]
  tinfoil: [Kitchen/Drawer, Kitchen/top_cabinet, Kitchen/bottom_cabinet]
  garbage: [Kitchen/GarbageCan]
  # the dog's things
  dog_collar: [Hallway/coatrack, Hallway/console_table]
  pet_food_supplement: [Kitchen/top_cabinet, Kitchen/bottom_cabinet]
  # living room things, decor and plants
  RemoteControl: [LivingRoom/CoffeeTable, LivingRoom/TVStand, LivingRoom/SideTable, LivingRoom/Sofa]
  quilt: [LivingRoom/Sofa, master_bedroom/Bed, master_bedroom/wardrobe]
  paperback book: [LivingRoom/bookcase, home office/bookshelf, master_bedroom/SideTable]
  HousePlant: [LivingRoom/windowsill, LivingRoom/SideTable]
  TableTopDecor: [LivingRoom/CoffeeTable, LivingRoom/SideTable, LivingRoom/bookcase, Kitchen/kitchen_table, Hallway/console_table]
  # electronics (the only desk is the home office's)
  Laptop: [home office/Desk]
  mouse (computer equipment): [home office/Desk]
  earphone: [home office/Desk, master_bedroom/SideTable]
  # bedroom things (the bedroom's SideTable is its nightstand)
  AlarmClock: [master_bedroom/SideTable, master_bedroom/Dresser]
  bracelet: [master_bedroom/Dresser, master_bedroom/SideTable]
  nightshirt: [master_bedroom/Dresser, master_bedroom/wardrobe, master_bedroom/Bed]
  blouse: [master_bedroom/wardrobe, master_bedroom/Dresser, master_bedroom/LaundryHamper]
  Wallet/Purse: [master_bedroom/Dresser, master_bedroom/SideTable, Hallway/console_table, Hallway/coatrack]
  # toys (the kids' room)
  TeddyBear: [kids_room/bunk_bed, kids_room/storage bin, kids_room/ShelvingUnit]
  rag doll: [kids_room/bunk_bed, kids_room/storage bin, kids_room/ShelvingUnit]
  toy_construction_set: [kids_room/storage bin, kids_room/ShelvingUnit]
  coloring material: [kids_room/ShelvingUnit, kids_room/storage bin]
  # bathroom things
  shower cap: [bathroom/bathroom cabinet, bathroom/Bathtub]
  Comb: [bathroom/bathroom cabinet, bathroom/washbasin, master_bedroom/Dresser]
  toilet_tissue: [bathroom/toilet_paper_holder, bathroom/bathroom cabinet]
  HandTowel: [bathroom/HandTowelHolder, bathroom/towel_rack, bathroom/bathroom cabinet]
  SoapBottle: [bathroom/washbasin, bathroom/Bathtub, Kitchen/Sink]
  # medicine
  thermometer: [bathroom/bathroom cabinet, Kitchen/top_cabinet]
  antidepressant: [bathroom/bathroom cabinet, master_bedroom/SideTable, Kitchen/top_cabinet]
  first-aid_kit: [bathroom/bathroom cabinet, Hallway/closet, Kitchen/top_cabinet]
  # desk and paper things
  pencil_sharpener: [home office/Desk]
  Pencil: [home office/Desk]
  clipboard: [home office/Desk, home office/bookshelf, home office/file_cabinet]
  passport: [home office/Safe, home office/file_cabinet, home office/Desk]
  Notepaper: [home office/Desk]
  # cleaning things (the hall closet)
  GarbageBag: [Kitchen/bottom_cabinet, Kitchen/Drawer, Hallway/closet]
  VacuumCleaner: [Hallway/closet]
  SprayBottle: [Hallway/closet, Kitchen/bottom_cabinet, bathroom/bathroom cabinet]
  stepladder: [Hallway/closet]
  # laundry things (the washer-dryer in the hall closet)
  laundry detergent: [Hallway/Shelf, Hallway/washer_dryer]
  ironing board: [Hallway/closet]
  # things kept by the door
  raincoat: [Hallway/coatrack, Hallway/closet]
  flip-flop (sandal): [Hallway/shoe_rack, master_bedroom/wardrobe]
  beanie: [Hallway/coatrack, Hallway/closet, master_bedroom/Dresser]
  KeyChain: [Hallway/console_table, Hallway/coatrack]
  postcard: [Hallway/console_table, home office/Desk]
  # tools (the toolbox in the hall closet)
  c-clamp: [Hallway/toolbox, Hallway/closet]
  file (tool): [Hallway/toolbox]
  Tape Measur/ Ruler: [Hallway/toolbox, home office/Desk]
  # sports things
  BasketBall: [kids_room/storage bin, Hallway/closet]
  volleyball: [Hallway/closet, kids_room/storage bin]
  mat (gym equipment): [Hallway/closet, master_bedroom/wardrobe]

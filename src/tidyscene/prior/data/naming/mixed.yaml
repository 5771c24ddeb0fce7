# Naming check set, mixed conventions (AI2-THOR / ProcTHOR CamelCase types beside LVIS's and
# HSSD's snake_case names, in one graph, as simulator and open-vocabulary scene graphs mix
# them). HELD OUT: measured once before and once after a change of the name matching, never
# used to choose one.
#
# What it is: one house of six rooms (Kitchen, LivingRoom, Bedroom, bathroom, garage,
# laundry_room: no dining room, home office, hallway or child's room; the only desk is the
# bedroom's, the kitchen has a kitchen_table), its receptacles and objects named with AI2-THOR
# object types (`SideTable`, `ShelvingUnit`, `CounterTop`, `Cabinet`, `Drawer`, `AlarmClock`)
# and with LVIS v1, HSSD and ScanNet200 names in snake_case (`bathroom_cabinet`, `toolbox`,
# `washing_machine`, `stapler_(stapling_machine)`, `tape_measure`), so one house holds both
# conventions, room names included. For each object, the places where a tidy person would put
# it away in THIS house.
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; names from the public lists in prior/data/vocabularies/
# (ai2thor.yaml, lvis.yaml, hssd.yaml, scannet200.yaml; ScanNet's spaces written as
# underscores), places from commonsense only, nothing from any benchmark's annotations, object
# lists or votes, and no object taken from Housekeep's val or test lists.
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, Cabinet, Drawer, Sink, StoveBurner, Microwave, dish_rack, kitchen_table, GarbageCan]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, SideTable, TVStand, ShelvingUnit, basket]
  Bedroom: [Bed, SideTable, Dresser, Desk, wardrobe, LaundryHamper, Shelf]
  bathroom: [Toilet, Sink, Bathtub, bathroom_cabinet, towel_rack, GarbageCan]
  garage: [ShelvingUnit, Cabinet, toolbox, storage_bin, recycling_bin]
  laundry_room: [washing_machine, clothes_dryer, laundry_basket, ironing_board, Shelf, Cabinet]
objects:
  # kitchen things
  Apple: [Kitchen/CounterTop, Kitchen/Fridge, Kitchen/kitchen_table]
  Egg: [Kitchen/Fridge]
  Lettuce: [Kitchen/Fridge]
  Bread: [Kitchen/CounterTop, Kitchen/Cabinet]
  milk: [Kitchen/Fridge]
  yogurt: [Kitchen/Fridge]
  peanut_butter: [Kitchen/Cabinet, Kitchen/Fridge]
  olive_oil: [Kitchen/Cabinet, Kitchen/CounterTop]
  cracker: [Kitchen/Cabinet]
  Mug: [Kitchen/Cabinet, Kitchen/dish_rack]
  Plate: [Kitchen/Cabinet, Kitchen/dish_rack]
  Fork: [Kitchen/Drawer]
  ButterKnife: [Kitchen/Drawer]
  can_opener: [Kitchen/Drawer]
  Ladle: [Kitchen/Drawer, Kitchen/Cabinet, Kitchen/CounterTop]
  Pan: [Kitchen/Cabinet, Kitchen/StoveBurner]
  Kettle: [Kitchen/StoveBurner, Kitchen/CounterTop]
  teapot: [Kitchen/Cabinet, Kitchen/CounterTop]
  SaltShaker: [Kitchen/CounterTop, Kitchen/Cabinet, Kitchen/kitchen_table]
  chopping_board: [Kitchen/CounterTop, Kitchen/Cabinet]
  DishSponge: [Kitchen/Sink]
  wine_bottle: [Kitchen/Fridge, Kitchen/Cabinet, Kitchen/CounterTop]
  paper_towel: [Kitchen/CounterTop, Kitchen/Cabinet]
  dishwasher_detergent: [Kitchen/Cabinet]
  # living room things
  RemoteControl: [LivingRoom/CoffeeTable, LivingRoom/TVStand, LivingRoom/Sofa, LivingRoom/SideTable]
  Newspaper: [LivingRoom/CoffeeTable, LivingRoom/basket, LivingRoom/ShelvingUnit, garage/recycling_bin]
  magazine: [LivingRoom/CoffeeTable, LivingRoom/basket, LivingRoom/ShelvingUnit]
  Vase: [LivingRoom/ShelvingUnit, LivingRoom/CoffeeTable, LivingRoom/TVStand, LivingRoom/SideTable, Kitchen/kitchen_table]
  Candle: [LivingRoom/CoffeeTable, LivingRoom/ShelvingUnit, LivingRoom/SideTable, LivingRoom/TVStand]
  Book: [LivingRoom/ShelvingUnit, Bedroom/Shelf, Bedroom/SideTable, Bedroom/Desk, LivingRoom/CoffeeTable]
  CD: [LivingRoom/TVStand, LivingRoom/ShelvingUnit]
  board_game: [LivingRoom/ShelvingUnit, LivingRoom/TVStand, LivingRoom/basket]
  Pillow: [Bedroom/Bed, LivingRoom/Sofa, LivingRoom/ArmChair]
  blanket: [LivingRoom/Sofa, Bedroom/Bed, Bedroom/wardrobe, LivingRoom/basket]
  TeddyBear: [Bedroom/Bed, Bedroom/Shelf, LivingRoom/basket]
  # bedroom things
  AlarmClock: [Bedroom/SideTable, Bedroom/Dresser]
  Laptop: [Bedroom/Desk]
  Pencil: [Bedroom/Desk]
  Pen: [Bedroom/Desk]
  stapler_(stapling_machine): [Bedroom/Desk]
  notebook: [Bedroom/Desk, Bedroom/Shelf]
  CellPhone: [Bedroom/SideTable, Bedroom/Desk, LivingRoom/SideTable, LivingRoom/CoffeeTable]
  Watch: [Bedroom/SideTable, Bedroom/Dresser]
  KeyChain: [LivingRoom/SideTable, Bedroom/Dresser, Bedroom/SideTable]
  CreditCard: [Bedroom/Dresser, Bedroom/Desk, Bedroom/SideTable]
  spectacles: [Bedroom/SideTable, Bedroom/Desk, Bedroom/Dresser]
  sweater: [Bedroom/Dresser, Bedroom/wardrobe]
  sock: [Bedroom/Dresser, Bedroom/LaundryHamper, laundry_room/laundry_basket]
  necktie: [Bedroom/wardrobe, Bedroom/Dresser]
  handbag: [Bedroom/wardrobe, Bedroom/Dresser]
  coat_hanger: [Bedroom/wardrobe, laundry_room/Shelf]
  Boots: [Bedroom/wardrobe, garage/ShelvingUnit]
  umbrella: [Bedroom/wardrobe, garage/ShelvingUnit]
  perfume: [Bedroom/Dresser, bathroom/bathroom_cabinet]
  # bathroom things
  SoapBar: [bathroom/Sink, bathroom/Bathtub, bathroom/bathroom_cabinet]
  ToiletPaper: [bathroom/Toilet, bathroom/bathroom_cabinet]
  toothbrush: [bathroom/Sink, bathroom/bathroom_cabinet]
  toothpaste: [bathroom/Sink, bathroom/bathroom_cabinet]
  shampoo: [bathroom/Bathtub, bathroom/bathroom_cabinet]
  HandTowel: [bathroom/towel_rack, bathroom/Sink, bathroom/bathroom_cabinet]
  Towel: [bathroom/towel_rack, bathroom/bathroom_cabinet]
  hair_dryer: [bathroom/bathroom_cabinet, Bedroom/Dresser]
  Plunger: [bathroom/Toilet, bathroom/bathroom_cabinet]
  ScrubBrush: [bathroom/Toilet, bathroom/bathroom_cabinet, laundry_room/Cabinet]
  # garage things
  hammer: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet]
  screwdriver: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet]
  wrench: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet]
  pliers: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet]
  drill: [garage/ShelvingUnit, garage/Cabinet, garage/toolbox]
  tape_measure: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet, Kitchen/Drawer]
  duct_tape: [garage/toolbox, garage/ShelvingUnit, garage/Cabinet]
  flashlight: [garage/ShelvingUnit, garage/Cabinet, garage/toolbox, Kitchen/Drawer]
  battery: [Kitchen/Drawer, garage/ShelvingUnit, garage/Cabinet, garage/toolbox, Bedroom/Desk]
  lightbulb: [garage/ShelvingUnit, garage/Cabinet, laundry_room/Shelf, laundry_room/Cabinet]
  BaseballBat: [garage/ShelvingUnit, garage/storage_bin, garage/Cabinet]
  BasketBall: [garage/storage_bin, garage/ShelvingUnit]
  soccer_ball: [garage/storage_bin, garage/ShelvingUnit]
  TennisRacket: [garage/ShelvingUnit, garage/storage_bin, garage/Cabinet, Bedroom/wardrobe]
  helmet: [garage/ShelvingUnit, garage/storage_bin, garage/Cabinet, Bedroom/wardrobe]
  WateringCan: [garage/ShelvingUnit, garage/Cabinet]
  # laundry room things
  detergent: [laundry_room/Shelf, laundry_room/Cabinet, laundry_room/washing_machine]
  iron_(for_clothing): [laundry_room/Shelf, laundry_room/Cabinet, laundry_room/ironing_board]
  clothespin: [laundry_room/Shelf, laundry_room/Cabinet, laundry_room/laundry_basket]
  SprayBottle: [laundry_room/Cabinet, laundry_room/Shelf, Kitchen/Cabinet, bathroom/bathroom_cabinet]
  cleansing_agent: [laundry_room/Cabinet, laundry_room/Shelf, Kitchen/Cabinet, bathroom/bathroom_cabinet]
  Cloth: [laundry_room/Cabinet, laundry_room/Shelf, Kitchen/Drawer, laundry_room/laundry_basket]

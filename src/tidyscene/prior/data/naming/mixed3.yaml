# Naming check set, a third house in mixed conventions: AI2-THOR / ProcTHOR CamelCase types
# (`PepperShaker`, `TowelHolder`, `ToiletPaperHanger`, `Ottoman`) beside Housekeep-style
# snake_case names from LVIS v1, HSSD, ScanNet200 and Housekeep's train objects
# (`chest_of_drawers`, `bathroom_vanity`, `football_(American)`, `portable_speaker`), in one
# graph, room names mixed too. HELD OUT: written and committed before any judge ran on it, to
# be measured once per candidate, never used to choose one.
#
# What it is: a six-room house (Kitchen, living_room, Bedroom, bathroom, Garage, LaundryRoom):
# no home office, hallway, dining room, pantry, storage room or child's room. The everyday
# entrance is through the garage into the laundry room, which is the mudroom (a coat rack, a
# shoe rack and a shelf for keys and gloves) and the cleaning cupboard (its `Cabinet`); the only
# desk stands in a corner of the living room; the kitchen has the dining table and a spice rack;
# the garage has a pegboard for tools, shelves and a crate for balls; the toys of the house's
# small child are kept in the living room's basket. For each object, the places where a tidy
# person would put it away in THIS house (used tableware may go into the dishwasher).
#
# How it was written: by the tidyscene developers from general household commonsense, blind:
# before any judge was run on it and without reading the knowledge table's places; every object
# and receptacle name from the public lists in prior/data/vocabularies/ (ai2thor.yaml,
# lvis.yaml, hssd.yaml, scannet200.yaml, housekeep.yaml's train objects; ScanNet's spaces
# written as underscores), places from commonsense only, nothing from any benchmark's
# annotations, object lists or votes, and no object taken from Housekeep's val or test lists
# (everyday words such as `bowl` are on those lists too, as on the public ones). At most a
# third of its object names are also in mixed.yaml.
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, refrigerator, kitchen_cabinet, Drawer, kitchen_sink, stove, dishwasher, DiningTable, spice_rack, trash_can]
  living_room: [couch, Ottoman, coffee_table, end_table, TVStand, bookcase, Desk, basket]
  Bedroom: [Bed, nightstand, chest_of_drawers, closet, clothes_hamper]
  bathroom: [Toilet, bathroom_vanity, shower, TowelHolder, ToiletPaperHanger, trash_bin]
  Garage: [shelves, pegboard, toolbox, crate, recycling_bin, GarbageCan]
  LaundryRoom: [washer_dryer, laundry_basket, Cabinet, Shelf, coat_rack, shoe_rack]
objects:
  # kitchen things
  Potato: [Kitchen/kitchen_cabinet, Kitchen/CounterTop]
  Tomato: [Kitchen/CounterTop, Kitchen/refrigerator]
  butter: [Kitchen/refrigerator]
  orange_juice: [Kitchen/refrigerator]
  cereal: [Kitchen/kitchen_cabinet]
  PepperShaker: [Kitchen/spice_rack, Kitchen/CounterTop, Kitchen/kitchen_cabinet, Kitchen/DiningTable]
  Bowl: [Kitchen/kitchen_cabinet, Kitchen/dishwasher]
  Cup: [Kitchen/kitchen_cabinet, Kitchen/dishwasher]
  wineglass: [Kitchen/kitchen_cabinet, Kitchen/dishwasher]
  Spoon: [Kitchen/Drawer, Kitchen/dishwasher]
  Knife: [Kitchen/Drawer, Kitchen/CounterTop]
  Spatula: [Kitchen/Drawer, Kitchen/CounterTop]
  frying_pan: [Kitchen/kitchen_cabinet, Kitchen/stove]
  colander: [Kitchen/kitchen_cabinet]
  AluminumFoil: [Kitchen/Drawer, Kitchen/kitchen_cabinet]
  # living room things and electronics
  RemoteControl: [living_room/coffee_table, living_room/TVStand, living_room/end_table, living_room/couch]
  Newspaper: [living_room/coffee_table, living_room/end_table, Garage/recycling_bin]
  joystick: [living_room/TVStand, living_room/coffee_table]
  portable_speaker: [living_room/bookcase, living_room/TVStand, living_room/Desk]
  Statue: [living_room/bookcase, living_room/TVStand, living_room/end_table]
  TissueBox: [living_room/coffee_table, living_room/end_table, Bedroom/nightstand]
  picture_frame: [living_room/bookcase, living_room/end_table, Bedroom/nightstand, Bedroom/chest_of_drawers]
  tablet: [living_room/Desk, living_room/coffee_table, Bedroom/nightstand]
  battery_charger: [living_room/Desk, Kitchen/Drawer, Bedroom/nightstand]
  Pillow: [Bedroom/Bed, living_room/couch]
  # desk things (no home office: the living room's desk)
  marker: [living_room/Desk]
  envelope: [living_room/Desk]
  binder: [living_room/Desk, living_room/bookcase]
  calculator: [living_room/Desk]
  scissors: [living_room/Desk, Kitchen/Drawer]
  # toys (no child's room: the living room's basket)
  stuffed_toy: [living_room/basket, Bedroom/Bed]
  doll: [living_room/basket, living_room/bookcase]
  toy_vehicle: [living_room/basket, living_room/bookcase]
  crayon: [living_room/basket, living_room/Desk]
  # bedroom things
  AlarmClock: [Bedroom/nightstand, Bedroom/chest_of_drawers]
  necklace: [Bedroom/chest_of_drawers, Bedroom/nightstand]
  wallet: [Bedroom/nightstand, Bedroom/chest_of_drawers, LaundryRoom/Shelf]
  pajamas: [Bedroom/chest_of_drawers, Bedroom/Bed, Bedroom/closet]
  shirt: [Bedroom/closet, Bedroom/chest_of_drawers, Bedroom/clothes_hamper]
  # bathroom things
  dental_floss: [bathroom/bathroom_vanity]
  SoapBottle: [bathroom/bathroom_vanity, bathroom/shower, Kitchen/kitchen_sink]
  shaving_cream: [bathroom/bathroom_vanity, bathroom/shower]
  bath_towel: [bathroom/TowelHolder, bathroom/bathroom_vanity, LaundryRoom/Shelf]
  ToiletPaper: [bathroom/ToiletPaperHanger, bathroom/bathroom_vanity, bathroom/Toilet]
  hairbrush: [bathroom/bathroom_vanity, Bedroom/chest_of_drawers]
  medicine: [bathroom/bathroom_vanity, Kitchen/kitchen_cabinet]
  # garage things: tools and sports
  handsaw: [Garage/pegboard, Garage/toolbox, Garage/shelves]
  crowbar: [Garage/pegboard, Garage/toolbox, Garage/shelves]
  shovel: [Garage/pegboard, Garage/shelves]
  flashlight: [Kitchen/Drawer, Garage/shelves, Garage/toolbox, Bedroom/nightstand]
  Dumbbell: [Garage/shelves, Garage/crate]
  baseball_glove: [Garage/crate, Garage/shelves]
  football_(American): [Garage/crate, Garage/shelves]
  skateboard: [Garage/shelves, Garage/crate]
  # laundry and cleaning things (the laundry room's cabinet)
  laundry_detergent: [LaundryRoom/Shelf, LaundryRoom/Cabinet, LaundryRoom/washer_dryer]
  broom: [LaundryRoom/Cabinet, Garage/pegboard]
  mop: [LaundryRoom/Cabinet]
  dustpan: [LaundryRoom/Cabinet]
  bucket: [LaundryRoom/Cabinet, Garage/shelves]
  VacuumCleaner: [LaundryRoom/Cabinet, Bedroom/closet]
  # things kept by the door (no hallway: the laundry room is the mudroom)
  coat: [LaundryRoom/coat_rack, Bedroom/closet]
  baseball_cap: [LaundryRoom/coat_rack, Bedroom/closet]
  shoe: [LaundryRoom/shoe_rack, Bedroom/closet]
  Boots: [LaundryRoom/shoe_rack, Bedroom/closet]
  umbrella: [LaundryRoom/coat_rack, LaundryRoom/shoe_rack, Bedroom/closet]
  KeyChain: [LaundryRoom/coat_rack, LaundryRoom/Shelf, Bedroom/nightstand, Bedroom/chest_of_drawers]
  backpack: [LaundryRoom/coat_rack, Bedroom/closet]

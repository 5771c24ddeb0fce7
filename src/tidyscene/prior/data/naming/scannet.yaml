# Naming check set, ScanNet-style (ScanNet200 class labels: lower case words).
#
# What it is: one house of ScanNet-like rooms (kitchen, living room, bedroom, bathroom,
# office: no dining room, hallway, laundry, garage or child's room), receptacles and objects
# named with ScanNet200 labels, and for each object the places where a tidy person would put
# it away in THIS house (`tidyscene prior check --set scannet`).
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; names from the ScanNet200 label list
# (prior/data/vocabularies/scannet200.yaml), places from commonsense only, no benchmark's
# annotations, object lists or votes. It steers nothing: it is reported once per shipped prior.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen cabinet, kitchen counter, refrigerator, sink, stove, microwave, dishwasher, trash can, dish rack, table]
  living room: [couch, coffee table, end table, tv stand, bookshelf, armchair, ottoman]
  bedroom: [bed, nightstand, dresser, closet, laundry hamper, shelf]
  bathroom: [toilet, bathroom vanity, bathroom cabinet, bathtub, rack, trash bin]
  office: [desk, office chair, file cabinet, bookshelf, printer, storage bin]
objects:
  pillow: [bedroom/bed, living room/couch, living room/armchair]
  book: [living room/bookshelf, office/bookshelf, bedroom/nightstand, bedroom/shelf, living room/coffee table, office/desk]
  clothes: [bedroom/closet, bedroom/dresser, bedroom/laundry hamper]
  keyboard: [office/desk]
  backpack: [bedroom/closet, office/desk, office/office chair]
  toilet paper: [bathroom/toilet, bathroom/bathroom cabinet, bathroom/bathroom vanity]
  blanket: [bedroom/bed, living room/couch, bedroom/closet]
  shoe: [bedroom/closet]
  laptop: [office/desk, living room/coffee table]
  paper: [office/desk, office/file cabinet, office/printer]
  plate: [kitchen/kitchen cabinet, kitchen/dish rack, kitchen/dishwasher]
  suitcase: [bedroom/closet]
  soap dispenser: [bathroom/bathroom vanity, kitchen/sink]
  telephone: [office/desk, living room/end table, bedroom/nightstand]
  clock: [bedroom/nightstand, living room/bookshelf, office/desk, living room/tv stand]
  cup: [kitchen/kitchen cabinet, kitchen/dish rack, kitchen/dishwasher]
  jacket: [bedroom/closet]
  paper towel roll: [kitchen/kitchen counter, kitchen/kitchen cabinet]
  ball: [office/storage bin, bedroom/closet, living room/ottoman]
  hat: [bedroom/closet, bedroom/shelf]
  mouse: [office/desk]
  scale: [bathroom/bathroom cabinet, bathroom/bathroom vanity]
  tissue box: [bedroom/nightstand, living room/end table, living room/coffee table, bathroom/bathroom vanity, office/desk]
  candle: [living room/coffee table, living room/end table, living room/bookshelf, living room/tv stand, bedroom/nightstand, bedroom/dresser]
  stuffed animal: [bedroom/bed, bedroom/shelf, bedroom/dresser]
  headphones: [office/desk, bedroom/nightstand]
  hair dryer: [bathroom/bathroom cabinet, bathroom/bathroom vanity, bedroom/dresser]
  water bottle: [kitchen/kitchen cabinet, kitchen/refrigerator, office/desk, kitchen/dish rack]
  purse: [bedroom/closet, bedroom/dresser]
  water pitcher: [kitchen/refrigerator, kitchen/kitchen cabinet, kitchen/kitchen counter]
  bowl: [kitchen/kitchen cabinet, kitchen/dish rack, kitchen/dishwasher]
  alarm clock: [bedroom/nightstand, bedroom/dresser]
  laundry detergent: [bathroom/bathroom cabinet, kitchen/kitchen cabinet, bedroom/closet]
  dumbbell: [bedroom/closet, office/storage bin, bedroom/shelf]
  cd case: [living room/tv stand, living room/bookshelf, office/bookshelf, office/desk]
  calendar: [office/desk, kitchen/kitchen counter]
  luggage: [bedroom/closet]
  coffee kettle: [kitchen/kitchen counter, kitchen/stove, kitchen/kitchen cabinet]
  case of water bottles: [kitchen/kitchen cabinet, kitchen/refrigerator, kitchen/kitchen counter]
  power strip: [office/desk, office/storage bin, living room/tv stand]
  toaster: [kitchen/kitchen counter, kitchen/kitchen cabinet]
  bag: [bedroom/closet, office/office chair]
  plunger: [bathroom/toilet, bathroom/bathroom cabinet]
  bottle: [kitchen/kitchen cabinet, kitchen/refrigerator, kitchen/kitchen counter, kitchen/trash can]
  tray: [kitchen/kitchen cabinet, kitchen/kitchen counter, living room/coffee table]

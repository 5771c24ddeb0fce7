# Naming check set, CamelCase (AI2-THOR / ProcTHOR object and room types).
#
# What it is: one ProcTHOR-style house (Kitchen, LivingRoom, Bedroom, Bathroom: no dining
# room, home office, hallway, laundry, garage or child's room), its receptacles and objects
# spelled as AI2-THOR types are, and for each object the places where a tidy person would put
# it away in THIS house. It checks that the judge reads simulator names and still finds the
# usual kind of place when the usual room is missing (`tidyscene prior check --set camelcase`).
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; names from the AI2-THOR object-type list
# (prior/data/vocabularies/ai2thor.yaml), places from commonsense only, no benchmark's
# annotations, object lists or votes. It steers nothing: it is reported once per shipped prior.
#
# License: MIT (c) the tidyscene developers.
house:
  Kitchen: [CounterTop, Fridge, Cabinet, Drawer, SinkBasin, StoveBurner, Microwave, CoffeeMachine, Toaster, GarbageCan, DiningTable, ShelvingUnit]
  LivingRoom: [Sofa, ArmChair, CoffeeTable, TVStand, SideTable, ShelvingUnit, Ottoman, GarbageCan]
  Bedroom: [Bed, SideTable, Dresser, Desk, Chair, LaundryHamper, ShelvingUnit, GarbageCan]
  Bathroom: [Toilet, SinkBasin, Cabinet, CounterTop, Bathtub, TowelHolder, HandTowelHolder, ToiletPaperHanger, GarbageCan]
objects:
  AlarmClock: [Bedroom/SideTable, Bedroom/Dresser, Bedroom/Desk]
  Apple: [Kitchen/CounterTop, Kitchen/Fridge, Kitchen/DiningTable]
  BaseballBat: [Bedroom/ShelvingUnit, LivingRoom/ShelvingUnit]
  BasketBall: [Bedroom/ShelvingUnit, LivingRoom/ShelvingUnit]
  Book: [LivingRoom/ShelvingUnit, Bedroom/ShelvingUnit, Bedroom/SideTable, LivingRoom/CoffeeTable, LivingRoom/SideTable, Bedroom/Desk]
  Bowl: [Kitchen/Cabinet, Kitchen/ShelvingUnit]
  Bread: [Kitchen/CounterTop, Kitchen/Cabinet, Kitchen/Fridge]
  ButterKnife: [Kitchen/Drawer, Kitchen/Cabinet]
  Candle: [LivingRoom/CoffeeTable, LivingRoom/SideTable, LivingRoom/ShelvingUnit, LivingRoom/TVStand, Kitchen/DiningTable, Bedroom/SideTable, Bedroom/Dresser, Bathroom/CounterTop]
  CD: [LivingRoom/TVStand, LivingRoom/ShelvingUnit, Bedroom/ShelvingUnit, Bedroom/Desk]
  CellPhone: [Bedroom/SideTable, Bedroom/Desk, LivingRoom/CoffeeTable, LivingRoom/SideTable]
  Cloth: [Kitchen/Cabinet, Kitchen/Drawer, Kitchen/SinkBasin, Bathroom/Cabinet, Bedroom/LaundryHamper]
  CreditCard: [Bedroom/Desk, Bedroom/SideTable, Bedroom/Dresser, LivingRoom/SideTable]
  Cup: [Kitchen/Cabinet, Kitchen/ShelvingUnit, Kitchen/CoffeeMachine]
  DishSponge: [Kitchen/SinkBasin, Kitchen/CounterTop, Kitchen/Cabinet]
  Dumbbell: [Bedroom/ShelvingUnit, LivingRoom/ShelvingUnit]
  Egg: [Kitchen/Fridge]
  Fork: [Kitchen/Drawer, Kitchen/Cabinet]
  HandTowel: [Bathroom/HandTowelHolder, Bathroom/TowelHolder, Bathroom/Cabinet]
  Kettle: [Kitchen/StoveBurner, Kitchen/CounterTop]
  KeyChain: [LivingRoom/SideTable, LivingRoom/CoffeeTable, Bedroom/SideTable, Bedroom/Dresser, Kitchen/CounterTop]
  Knife: [Kitchen/Drawer, Kitchen/CounterTop, Kitchen/Cabinet]
  Ladle: [Kitchen/Drawer, Kitchen/Cabinet, Kitchen/CounterTop]
  Laptop: [Bedroom/Desk, LivingRoom/CoffeeTable]
  Lettuce: [Kitchen/Fridge]
  Mug: [Kitchen/Cabinet, Kitchen/ShelvingUnit, Kitchen/CoffeeMachine]
  Newspaper: [LivingRoom/CoffeeTable, LivingRoom/SideTable, LivingRoom/ShelvingUnit, Kitchen/DiningTable]
  Pan: [Kitchen/StoveBurner, Kitchen/Cabinet]
  PaperTowelRoll: [Kitchen/CounterTop, Kitchen/Cabinet]
  Pen: [Bedroom/Desk]
  Pencil: [Bedroom/Desk]
  PepperShaker: [Kitchen/CounterTop, Kitchen/Cabinet, Kitchen/DiningTable]
  Pillow: [Bedroom/Bed, LivingRoom/Sofa, LivingRoom/ArmChair]
  Plate: [Kitchen/Cabinet, Kitchen/ShelvingUnit]
  Plunger: [Bathroom/Cabinet, Bathroom/Toilet]
  Pot: [Kitchen/StoveBurner, Kitchen/Cabinet]
  Potato: [Kitchen/Cabinet, Kitchen/CounterTop, Kitchen/ShelvingUnit, Kitchen/Fridge]
  RemoteControl: [LivingRoom/CoffeeTable, LivingRoom/TVStand, LivingRoom/SideTable, LivingRoom/Sofa]
  SaltShaker: [Kitchen/CounterTop, Kitchen/Cabinet, Kitchen/DiningTable]
  ScrubBrush: [Bathroom/Cabinet, Bathroom/Toilet, Kitchen/SinkBasin, Kitchen/Cabinet]
  SoapBar: [Bathroom/SinkBasin, Bathroom/Bathtub, Bathroom/CounterTop, Bathroom/Cabinet]
  SoapBottle: [Bathroom/SinkBasin, Bathroom/CounterTop, Bathroom/Bathtub, Bathroom/Cabinet, Kitchen/SinkBasin]
  Spatula: [Kitchen/Drawer, Kitchen/Cabinet, Kitchen/CounterTop]
  Spoon: [Kitchen/Drawer, Kitchen/Cabinet]
  SprayBottle: [Bathroom/Cabinet, Kitchen/Cabinet]
  Statue: [LivingRoom/ShelvingUnit, LivingRoom/TVStand, LivingRoom/SideTable, LivingRoom/CoffeeTable, Bedroom/ShelvingUnit, Bedroom/Dresser]
  TeddyBear: [Bedroom/Bed, Bedroom/ShelvingUnit, Bedroom/Dresser]
  TennisRacket: [Bedroom/ShelvingUnit, LivingRoom/ShelvingUnit]
  TissueBox: [Bedroom/SideTable, LivingRoom/SideTable, LivingRoom/CoffeeTable, Bathroom/CounterTop, Bathroom/Cabinet, Bedroom/Desk]
  ToiletPaper: [Bathroom/ToiletPaperHanger, Bathroom/Cabinet, Bathroom/Toilet]
  Tomato: [Kitchen/Fridge, Kitchen/CounterTop]
  Towel: [Bathroom/TowelHolder, Bathroom/Cabinet]
  Vase: [LivingRoom/CoffeeTable, LivingRoom/SideTable, LivingRoom/ShelvingUnit, LivingRoom/TVStand, Kitchen/DiningTable, Bedroom/Dresser]
  Watch: [Bedroom/SideTable, Bedroom/Dresser]
  WineBottle: [Kitchen/Fridge, Kitchen/Cabinet, Kitchen/CounterTop, Kitchen/ShelvingUnit, Kitchen/DiningTable]

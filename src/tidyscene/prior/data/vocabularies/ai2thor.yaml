# AI2-THOR / ProcTHOR object types (CamelCase), as published.
# Source: allenai/ai2thor-rearrangement, rearrange/constants.py, REARRANGE_SIM_OBJECTS
# (commit 3e0941d30d11424d0081fa54dd4b6487d273dd6c; the AI2-THOR object types of
# https://ai2thor.allenai.org/ithor/documentation/objects/object-types). AI2-THOR:
# Kolve et al. 2017, ProcTHOR: Deitke et al. 2022, Allen Institute for AI, Apache-2.0.
# Licence of this file: MIT (tidyscene); the names are the upstream list's, credited above.
#
# `names` is the list as published (coverage in docs/names.md); `objects` / `receptacles` map
# the names the table's own spellings miss to its kinds (places come from the table only).
vocabulary: AI2-THOR / ProcTHOR object types
convention: CamelCase
objects:
  AppleSliced: leftovers
  Bottle: water_bottle
  BreadSliced: bread
  EggCracked: leftovers
  LettuceSliced: leftovers
  PotatoSliced: leftovers
  TomatoSliced: leftovers
receptacles: {}
# Types whose AI2-THOR meaning is not the plain words' (read only when spelled exactly so):
# AI2-THOR's ScrubBrush is the toilet brush of its bathrooms (it spawns beside the toilet; the
# table's plain `scrub_brush` is a dish brush).
spelled:
  ScrubBrush: toilet_brush
names:
- AlarmClock
- AluminumFoil
- Apple
- AppleSliced
- ArmChair
- BaseballBat
- BasketBall
- Bathtub
- BathtubBasin
- Bed
- Blinds
- Book
- Boots
- Bottle
- Bowl
- Box
- Bread
- BreadSliced
- ButterKnife
- Cabinet
- Candle
- CD
- CellPhone
- Chair
- Cloth
- CoffeeMachine
- CoffeeTable
- CounterTop
- CreditCard
- Cup
- Curtains
- Desk
- DeskLamp
- Desktop
- DiningTable
- DishSponge
- DogBed
- Drawer
- Dresser
- Dumbbell
- Egg
- EggCracked
- Faucet
- Floor
- FloorLamp
- Footstool
- Fork
- Fridge
- GarbageBag
- GarbageCan
- HandTowel
- HandTowelHolder
- HousePlant
- Kettle
- KeyChain
- Knife
- Ladle
- Laptop
- LaundryHamper
- Lettuce
- LettuceSliced
- LightSwitch
- Microwave
- Mirror
- Mug
- Newspaper
- Ottoman
- Painting
- Pan
- PaperTowel
- Pen
- Pencil
- PepperShaker
- Pillow
- Plate
- Plunger
- Poster
- Pot
- Potato
- PotatoSliced
- RemoteControl
- RoomDecor
- Safe
- SaltShaker
- ScrubBrush
- Shelf
- ShelvingUnit
- ShowerCurtain
- ShowerDoor
- ShowerGlass
- ShowerHead
- SideTable
- Sink
- SinkBasin
- SoapBar
- SoapBottle
- Sofa
- Spatula
- Spoon
- SprayBottle
- Statue
- Stool
- StoveBurner
- StoveKnob
- TableTopDecor
- TargetCircle
- TeddyBear
- Television
- TennisRacket
- TissueBox
- Toaster
- Toilet
- ToiletPaper
- ToiletPaperHanger
- Tomato
- TomatoSliced
- Towel
- TowelHolder
- TVStand
- VacuumCleaner
- Vase
- Watch
- WateringCan
- Window
- WineBottle

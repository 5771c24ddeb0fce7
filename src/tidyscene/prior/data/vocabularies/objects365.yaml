# Objects365 v2 category names, as published.
# Source: open-mmlab/mmdetection, mmdet/datasets/objects365.py, Objects365V2Dataset.CLASSES
# (commit 0d8877bc6b8c6b5adc1a56dc7c78cfe9db2b73f7; spelling as upstream, e.g. 'Dinning Table').
# Objects365: Shao et al. 2019, CC BY 4.0.
# Licence of this file: MIT (tidyscene); the names are the upstream list's, credited above.
#
# `names` is the list as published (coverage in docs/names.md); `objects` / `receptacles` map
# the names the table's own spellings miss to its kinds (places come from the table only).
vocabulary: Objects365 v2
convention: Title Case, a/b alternatives
objects:
  Ballon: party_supplies
  Baozi: leftovers
  Baseball: baseball_bat
  Billards: billiards
  Board Eraser: marker
  Bottle: water_bottle
  Brush: hairbrush
  Canned: canned_soup
  Cleaning Products: surface_spray
  Cosmetics: lipstick
  Cosmetics Brush/Eyeliner Pencil: makeup_brush
  Cosmetics Mirror: hand_mirror
  Cue: billiards
  Dessert: cake
  Dumpling: leftovers
  earphone: headphones
  Egg tart: cake
  Electric Drill: power_drill
  Extention Cord: extension_cord
  Game board: board_game
  Green Onion: onion
  Green Vegetables: lettuce
  Hamburger: leftovers
  Hamimelon: melon
  Meat ball: leftovers
  Mushroon: mushroom
  Noddles: pasta
  Notepaper: notebook
  Other Balls: toy_ball
  Other Shoes: dress_shoes
  Pepper: bell_pepper
  Poker Card: playing_cards
  Red Cabbage: broccoli
  Scale: bathroom_scale
  Skating and Skiing shoes: skateboard
  Skiboard: ski_equipment
  Soccer: sports_ball
  Table Tennis: table_tennis_set
  Table Teniis paddle: tennis_racket
  Tennis: tennis_racket
  Tissue: tissues
  Toiletry: makeup_bag
  Tong: tongs
receptacles:
  Trash bin Can: trash_can
  Dinning Table: dining_table
  Bakset: laundry_basket
names:
- Person
- Sneakers
- Chair
- Other Shoes
- Hat
- Car
- Lamp
- Glasses
- Bottle
- Desk
- Cup
- Street Lights
- Cabinet/shelf
- Handbag/Satchel
- Bracelet
- Plate
- Picture/Frame
- Helmet
- Book
- Gloves
- Storage box
- Boat
- Leather Shoes
- Flower
- Bench
- Potted Plant
- Bowl/Basin
- Flag
- Pillow
- Boots
- Vase
- Microphone
- Necklace
- Ring
- SUV
- Wine Glass
- Belt
- Moniter/TV
- Backpack
- Umbrella
- Traffic Light
- Speaker
- Watch
- Tie
- Trash bin Can
- Slippers
- Bicycle
- Stool
- Barrel/bucket
- Van
- Couch
- Sandals
- Bakset
- Drum
- Pen/Pencil
- Bus
- Wild Bird
- High Heels
- Motorcycle
- Guitar
- Carpet
- Cell Phone
- Bread
- Camera
- Canned
- Truck
- Traffic cone
- Cymbal
- Lifesaver
- Towel
- Stuffed Toy
- Candle
- Sailboat
- Laptop
- Awning
- Bed
- Faucet
- Tent
- Horse
- Mirror
- Power outlet
- Sink
- Apple
- Air Conditioner
- Knife
- Hockey Stick
- Paddle
- Pickup Truck
- Fork
- Traffic Sign
- Ballon
- Tripod
- Dog
- Spoon
- Clock
- Pot
- Cow
- Cake
- Dinning Table
- Sheep
- Hanger
- Blackboard/Whiteboard
- Napkin
- Other Fish
- Orange/Tangerine
- Toiletry
- Keyboard
- Tomato
- Lantern
- Machinery Vehicle
- Fan
- Green Vegetables
- Banana
- Baseball Glove
- Airplane
- Mouse
- Train
- Pumpkin
- Soccer
- Skiboard
- Luggage
- Nightstand
- Tea pot
- Telephone
- Trolley
- Head Phone
- Sports Car
- Stop Sign
- Dessert
- Scooter
- Stroller
- Crane
- Remote
- Refrigerator
- Oven
- Lemon
- Duck
- Baseball Bat
- Surveillance Camera
- Cat
- Jug
- Broccoli
- Piano
- Pizza
- Elephant
- Skateboard
- Surfboard
- Gun
- Skating and Skiing shoes
- Gas stove
- Donut
- Bow Tie
- Carrot
- Toilet
- Kite
- Strawberry
- Other Balls
- Shovel
- Pepper
- Computer Box
- Toilet Paper
- Cleaning Products
- Chopsticks
- Microwave
- Pigeon
- Baseball
- Cutting/chopping Board
- Coffee Table
- Side Table
- Scissors
- Marker
- Pie
- Ladder
- Snowboard
- Cookies
- Radiator
- Fire Hydrant
- Basketball
- Zebra
- Grape
- Giraffe
- Potato
- Sausage
- Tricycle
- Violin
- Egg
- Fire Extinguisher
- Candy
- Fire Truck
- Billards
- Converter
- Bathtub
- Wheelchair
- Golf Club
- Briefcase
- Cucumber
- Cigar/Cigarette
- Paint Brush
- Pear
- Heavy Truck
- Hamburger
- Extractor
- Extention Cord
- Tong
- Tennis Racket
- Folder
- American Football
- earphone
- Mask
- Kettle
- Tennis
- Ship
- Swing
- Coffee Machine
- Slide
- Carriage
- Onion
- Green beans
- Projector
- Frisbee
- Washing Machine/Drying Machine
- Chicken
- Printer
- Watermelon
- Saxophone
- Tissue
- Toothbrush
- Ice cream
- Hotair ballon
- Cello
- French Fries
- Scale
- Trophy
- Cabbage
- Hot dog
- Blender
- Peach
- Rice
- Wallet/Purse
- Volleyball
- Deer
- Goose
- Tape
- Tablet
- Cosmetics
- Trumpet
- Pineapple
- Golf Ball
- Ambulance
- Parking meter
- Mango
- Key
- Hurdle
- Fishing Rod
- Medal
- Flute
- Brush
- Penguin
- Megaphone
- Corn
- Lettuce
- Garlic
- Swan
- Helicopter
- Green Onion
- Sandwich
- Nuts
- Speed Limit Sign
- Induction Cooker
- Broom
- Trombone
- Plum
- Rickshaw
- Goldfish
- Kiwi fruit
- Router/modem
- Poker Card
- Toaster
- Shrimp
- Sushi
- Cheese
- Notepaper
- Cherry
- Pliers
- CD
- Pasta
- Hammer
- Cue
- Avocado
- Hamimelon
- Flask
- Mushroon
- Screwdriver
- Soap
- Recorder
- Bear
- Eggplant
- Board Eraser
- Coconut
- Tape Measur/ Ruler
- Pig
- Showerhead
- Globe
- Chips
- Steak
- Crosswalk Sign
- Stapler
- Campel
- Formula 1
- Pomegranate
- Dishwasher
- Crab
- Hoverboard
- Meat ball
- Rice Cooker
- Tuba
- Calculator
- Papaya
- Antelope
- Parrot
- Seal
- Buttefly
- Dumbbell
- Donkey
- Lion
- Urinal
- Dolphin
- Electric Drill
- Hair Dryer
- Egg tart
- Jellyfish
- Treadmill
- Lighter
- Grapefruit
- Game board
- Mop
- Radish
- Baozi
- Target
- French
- Spring Rolls
- Monkey
- Rabbit
- Pencil Case
- Yak
- Red Cabbage
- Binoculars
- Asparagus
- Barbell
- Scallop
- Noddles
- Comb
- Dumpling
- Oyster
- Table Teniis paddle
- Cosmetics Brush/Eyeliner Pencil
- Chainsaw
- Eraser
- Lobster
- Durian
- Okra
- Lipstick
- Cosmetics Mirror
- Curling
- Table Tennis

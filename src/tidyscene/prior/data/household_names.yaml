# Household names for tidyscene's knowledge table, matcher version 3 (tidyscene/prior/knowledge.py,
# module docstring "Matcher version 3"): how the room changes what a receptacle is, which rooms
# serve as others, and the few entries the public vocabularies (vocabularies/*.yaml) needed.
#
# How it was written: by the tidyscene developers from general household commonsense, the same
# way as household_knowledge.yaml. Spellings come from the public vocabularies named in each
# vocabularies/*.yaml file's header; no place comes from any benchmark's annotations, object
# lists or votes.
#
# Licence: MIT (same as the tidyscene project).

# Rooms the table files under another (room_synonyms), told apart: a guest room (a spare room)
# is a bedroom kept for guests. It serves as a bedroom (room_serves), a rank after the
# household's own: the clothes, the nightwear and the bedside things go to the bedroom they
# are used in, not onto the guest bed; a house with no other bedroom keeps them there. It
# reads receptacle spellings as a bedroom does (its side table is a nightstand).
rooms_told_apart:
  guest_room: {of: bedroom, spellings: [guest_room, guest_bedroom, spare_room, spare_bedroom]}

# A room that serves as other rooms: the other room's places count here at ROOM_ALSO (a child's
# room is a bedroom too: a pillow's bed, a nightstand's alarm clock), after the room's own.
room_serves:
  childs_room: [bedroom]
  guest_room: [bedroom]
  playroom: [childs_room]
  television_room: [living_room]
  laundry_room: [utility_room]
  utility_room: [laundry_room]
  garden_shed: [garage]
  storage_room: [closet]

# A room the house lacks is there where another room holds its furniture: two of these kinds
# in one room make it serve as that room too (as room_serves does; its own places come first).
# An open-plan kitchen with the sofa, the coffee table and the tv stand is the house's sitting
# room; a utility room or a living room with the coat rack and the shoe rack by the door is the
# entry. One piece alone (an armchair in a bedroom, a coat hook in a bathroom) makes no room.
room_furnished_as:
  living_room: [sofa, coffee_table, tv_stand, armchair]
  corridor: [coat_rack, shoe_rack, umbrella_stand, key_rack]
  laundry_room: [washer, dryer, ironing_board]

# A room the house lacks, and the rooms that take its things when it does, best first (a desk
# in the bedroom is the home office's desk; a house without a garage keeps the sports gear in a
# closet or the bedroom). Matcher 3's absent-room rule credits the missing room's places in the
# first of them that the house has at ABSENT_ROOM, in the next ones a rank later each (a generic
# kind -- shelf, cabinet, box, table -- only when the house has none of the object's rooms);
# only when none of them is in the house does the usual place count anywhere. A flat without a
# garage, storage room or utility room keeps their things (tools, the ladder, sports gear) in
# its hallway's store, the hall closet or cabinet: the corridor is their last stand-in.
room_stands_in:
  home_office: [guest_room, bedroom, living_room]
  exercise_room: [bedroom, living_room, garage]
  playroom: [childs_room, living_room, bedroom]
  childs_room: [bedroom]
  television_room: [living_room]
  dining_room: [kitchen, living_room]
  pantry_room: [kitchen]
  closet: [bedroom, corridor]
  corridor: [lobby, living_room]
  lobby: [corridor, living_room]
  garage: [garden_shed, storage_room, utility_room, corridor]
  garden_shed: [garage, storage_room]
  utility_room: [laundry_room, garage]
  laundry_room: [utility_room, bathroom]
  storage_room: [closet, garage, utility_room, corridor]
  patio: [garage, garden_shed]

# A receptacle kind a house may lack, and the kinds that keep its things instead, best first
# (boots stand in the wardrobe where there is no shoe rack; keys lie on a side table where
# there is no hall table or key hook); `ROOM/*`: every place of a room the house lacks (a
# utility room's things go in a utility cupboard, a walk-in closet's in a wardrobe). Matcher
# 3's absent-room rule reads them for a place of a room the house lacks and for a `*` place:
# the first kind takes the place one rank later (KIND_STAND_IN), each next one a rank later
# again, in the rooms the place's own kind would count in. Never a generic kind (shelf,
# cabinet, box, table): any shelf would take the boots. `ROOM/KIND` stands in only in that room
# (or one serving as it): a flat's hall closet keeps the vacuum, broom and mop, a bedroom's
# wardrobe does not. A room the house has but that lacks the place's kind (a hallway without a
# coat rack) takes the place in a kind standing in there (its closet) too, where the house's
# receptacles are known. A hall closet is the flat's store: a missing garage's or storage
# room's things (the ladder, the ice skates, the drill) go in it. So is a closet in the living
# room (the cupboard under the stairs, by the front door): a living room's wardrobe is no
# clothes wardrobe. A list is one rank: a hall closet and a living room's closet are the same
# store (a house seldom has both). `KIND:PART` names a part of a kind with parts: a kitchen
# keeps the cleaning things in the cupboard under the sink, not in a wall cupboard.
receptacle_stands_in:
  shoe_rack: [wardrobe]
  coat_rack: [corridor/wardrobe, wardrobe]
  umbrella_stand: [coat_rack, corridor/wardrobe, shoe_rack, wardrobe]
  key_rack: [console_table, side_table, dresser]
  console_table: [side_table, dresser]
  cleaning_cabinet: [[corridor/wardrobe, living_room/wardrobe], "kitchen_cabinet:lower"]
  workbench: [tool_cabinet]
  closet/*: [wardrobe]
  garage/*: [[corridor/wardrobe, living_room/wardrobe]]
  storage_room/*: [[corridor/wardrobe, living_room/wardrobe]]
  utility_room/*: [cleaning_cabinet]
  pantry_room/*: [kitchen_cabinet]

# Rooms outside the house, and the kinds at home there: a place of any room (`*`: a cleaning
# cupboard, a freezer, a linen cabinet) is any room indoors. A garden shed keeps the tools, the
# garden things and the sports gear (its own places and a garage's, which it serves as), not
# the vacuum cleaner or the mop because a garage shelf is a cleaning cupboard's kin: those go to
# the indoor store. The bins and garden storage stand outdoors too.
outdoors:
  rooms: [garden_shed, patio]
  kinds: [garden_storage, barbecue, trash_can, recycling_bin]

# Stores kept for one kind of thing: a bookcase holds the books, a filing cabinet the papers, a
# tool cabinet the tools, a bar cabinet the drinks, a linen cupboard the linen. A room standing
# in for a missing one lends its shelves and cupboards (the kitchen's or the bathroom's cabinet,
# the garage's shelving) for that room's shelf or cabinet, not these: a playroom's shelf of
# crayons is no bookcase in the living room.
single_purpose: [bookshelf, filing_cabinet, tool_cabinet, bar_cabinet, linen_cabinet]

# Kinds of one family the table does not relate (`related` in household_knowledge.yaml, for
# matcher 3 only): a toy box is a box for toys, so the bin, box or basket of the room where the
# toys are kept takes a toy box's things, at GENERIC, in the rooms its places count in.
related:
  toy_box: [storage_box]

# Spellings whose kind depends on the room (snake_case; CamelCase is split first: SideTable is
# side_table). A room not listed keeps the spelling's own kind. One hook by the door is where
# the keys hang (the coats have their rack or its row of hooks).
receptacles_by_room:
  side_table: {bedroom: nightstand, childs_room: nightstand}
  end_table: {bedroom: nightstand, childs_room: nightstand}
  stand: {bedroom: nightstand, childs_room: nightstand, living_room: side_table, television_room: tv_stand}
  table: {kitchen: kitchen_table, dining_room: dining_table, living_room: coffee_table, television_room: coffee_table, home_office: desk, childs_room: craft_table, playroom: craft_table, garage: workbench}
  cabinet: {kitchen: kitchen_cabinet, pantry_room: kitchen_cabinet, bathroom: bathroom_cabinet, home_office: filing_cabinet, garage: garage_shelf, laundry_room: cleaning_cabinet, utility_room: cleaning_cabinet, dining_room: sideboard, bedroom: dresser, closet: wardrobe}
  cabinets: {kitchen: kitchen_cabinet, bathroom: bathroom_cabinet}
  cupboard: {bathroom: bathroom_cabinet, laundry_room: cleaning_cabinet, utility_room: cleaning_cabinet, bedroom: wardrobe, corridor: cabinet}
  bottom_cabinet: {bathroom: bathroom_cabinet, bedroom: dresser, childs_room: dresser, garage: garage_shelf, utility_room: cleaning_cabinet, laundry_room: cleaning_cabinet, dining_room: sideboard, living_room: cabinet, home_office: cabinet, corridor: cabinet, lobby: cabinet, closet: wardrobe, television_room: tv_stand, playroom: toy_box, storage_room: cabinet}
  top_cabinet: {bathroom: bathroom_cabinet, utility_room: cleaning_cabinet, laundry_room: cleaning_cabinet, home_office: cabinet, childs_room: cabinet, bedroom: wardrobe, garage: garage_shelf}
  drawer: {kitchen: kitchen_cabinet, bathroom: bathroom_cabinet, bedroom: dresser, childs_room: dresser, home_office: desk, garage: tool_cabinet}
  drawers: {kitchen: kitchen_cabinet, bathroom: bathroom_cabinet, bedroom: dresser, childs_room: dresser, home_office: desk}
  counter: {bathroom: bathroom_cabinet}
  counter_top: {bathroom: bathroom_cabinet}
  countertop: {bathroom: bathroom_cabinet}
  dresser: {bathroom: bathroom_cabinet}
  shelf: {garage: garage_shelf, garden_shed: garage_shelf}
  shelves: {garage: garage_shelf, garden_shed: garage_shelf}
  shelving_unit: {garage: garage_shelf, garden_shed: garage_shelf}
  shelving: {garage: garage_shelf, garden_shed: garage_shelf}
  storage_shelf: {closet: shelf, storage_room: shelf}
  rack: {garage: garage_shelf, bathroom: towel_rack, laundry_room: dryer, kitchen: dish_rack, corridor: coat_rack, lobby: coat_rack}
  cart: {kitchen: counter, bathroom: bathroom_cabinet, garage: tool_cabinet}
  bin: {kitchen: trash_can, bathroom: trash_can, home_office: trash_can, living_room: trash_can, television_room: trash_can, dining_room: trash_can, bedroom: trash_can, laundry_room: laundry_basket, childs_room: toy_box, playroom: toy_box}
  basket: {childs_room: toy_box, playroom: toy_box, living_room: storage_box, television_room: storage_box, kitchen: storage_box, dining_room: storage_box, corridor: storage_box, lobby: storage_box, home_office: storage_box, garage: storage_box}
  box: {childs_room: toy_box, playroom: toy_box}
  chest: {childs_room: toy_box, playroom: toy_box, living_room: storage_box, corridor: storage_box, kitchen: storage_box}
  storage_box: {childs_room: toy_box, playroom: toy_box}
  bench: {corridor: shoe_rack, lobby: shoe_rack, garage: workbench}
  hook: {corridor: key_rack, lobby: key_rack}
  hooks: {corridor: coat_rack, lobby: coat_rack}

# Small stores a kitchen keeps in its odds-and-ends drawer, not on a cupboard shelf: batteries, a
# torch, matches and lighters, tape, scissors, pens, notes, clips and rubber bands, straws. For
# these entries the table's `kitchen/kitchen_cabinet` place names the drawer part (as cutlery's
# does), so a kitchen `Drawer` ranks before a plain `Cabinet` (a part not known: PART_UNKNOWN).
# Table linen (place mats, napkins, tablecloths) lies flat in a kitchen drawer, where the
# dining room's sideboard is not there to take it. The cleaning things and the bags a kitchen
# keeps are under the sink, in its lower cupboard (as the bin bags and sprays already are).
place_parts:
  kitchen/kitchen_cabinet:drawer: [batteries, used_battery, flashlight, matches, tape, scissors, pen, sticky_notes, paper_clips, reusable_straw, placemat, tablecloth, paper_napkins, cocktail_napkins]
  kitchen/kitchen_cabinet:lower: [microfiber_cloth, broom, floor_cleaner, furniture_polish, cleaning_caddy, shopping_bag]

# Receptacle kinds the table folds into another, told apart here (spellings move to the new
# kind): a toilet-roll holder holds the roll in use and nothing else (the plunger and the toilet
# brush stand by the toilet); the toilet paper's first place is the holder. The dog's lead and
# collar hang by the door with the keys, on the key hook.
receptacle_kinds:
  toilet_roll_holder: [toilet_paper_hanger, toilet_paper_holder, toilet_roll_holder]
kept_first:
  bathroom/toilet_roll_holder: [toilet_paper]
  "*/key_rack": [dog_leash]

# A place appended after an entry's own ones, for a house without the entry's rooms: ironing
# things are kept in a laundry or utility room and, where the house has neither, in the
# bedroom's wardrobe -- not in the bathroom that stands in for the laundry room because the
# washing machine is there (the house then has one of the entry's rooms, so no room standing in
# takes a generic shelf or cabinet for it).
also_kept:
  bedroom/wardrobe: [iron, ironing_board_cover]

# Names the table gives to one entry that mean another (WordNet: a dishrag or dishcloth is "a
# cloth for washing dishes", kept at the sink with the sponge; the table files them with the
# tea towels, which dry the dishes).
senses:
  dishcloth: sponge
  dish_cloth: sponge
  dish_rag: sponge
  # a headset is headphones with a microphone (WordNet), worn for calls at the computer: kept
  # at the desk with the microphone and webcam, not on the nightstand with the earbuds
  headset: webcam
  # a piggy bank is a child's money box, not the loose change in it
  piggy_bank: coin_bank
  money_box: coin_bank
  # a shower cap is a plastic cap kept dry in the bathroom cabinet; the table files it with
  # the hair towels and turbans, which hang to dry on the towel rack
  shower_cap: bath_cap

# Scene names that hold nothing put away (pet beds, fixtures and computers named by simulators:
# a desktop computer is no desk).
not_receptacles: [dog_bed, pet_bed, cat_bed, laptop, desktop, desktop_computer, computer, shower_curtain, shower_door, shower_glass, shower_head, showerhead, light_switch, stove_knob, faucet, doorway, door_frame, doorframe, window_frame, floor_lamp, desk_lamp, room_decor]

# Dataset prefixes dropped from a name before it is matched (ReplicaCAD's frl_apartment_sofa).
strip_prefixes: [frl_apartment_]

# Entries the public vocabularies needed that household_knowledge.yaml lacks (same format as
# household_knowledge_additions.yaml: aliases are names, places best first, commonsense).
# `clothes`: the table had kinds of clothing and clean or dirty laundry but no plain word for
# clothing, so ScanNet200's `clothes` was read as a plural of `cloth` (a cleaning cloth).
# `ironing_board`: the table knew it only as a receptacle kind, so the object matched its cover
# by embedding. It stands folded where the laundry is done, else in the hall closet.
# `coin_bank`: a piggy bank or money box is a child's, kept on its shelf or chest of drawers.
# `bath_cap`: a shower cap (the table's `shower_cap` is the hair towels' and turbans' entry,
# hung on the towel rack) is kept in the bathroom cabinet, last on the rack to dry.
objects:
  ironing_board: {aliases: [ironing_table, ironing_boards], places: [laundry_room/cleaning_cabinet, utility_room/cleaning_cabinet, corridor/wardrobe, storage_room/cabinet, bedroom/wardrobe]}
  coin_bank: {aliases: [savings_box], places: [childs_room/shelf, childs_room/dresser, bedroom/dresser, bedroom/shelf]}
  bath_cap: {aliases: [], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bathroom/towel_rack]}
  clothes: {aliases: [clothing, garments, garment, clothing_item], places: [bedroom/wardrobe, bedroom/dresser, closet/wardrobe, laundry_room/laundry_basket]}

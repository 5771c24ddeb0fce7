# Household knowledge table for tidyscene: where ordinary household objects belong.
#
# What it is: for each everyday object kind (with aliases as scene graphs might spell them) an
# ordered list of acceptable places "ROOM/RECEPTACLE_KIND", best first, where a tidy person would
# put the object away or keep it ("*" = any room). `rubbish: true` marks things that belong in the
# trash / recycling / compost. `receptacles` maps canonical receptacle kinds to the snake_case
# spellings scene graphs use for them (each spelling belongs to exactly one kind).
# `room_synonyms` names the rooms other ways (ensuite, mudroom, workshop, shed); `generic_heads`,
# `qualifier_stopwords` and `related` steer how compound receptacle names fall back; `modifiers`
# says how state words (dirty, spare, frozen, empty ...) change an object's places. How each is
# read: the module docstring of tidyscene/prior/knowledge.py.
#
# How it was written: authored by the tidyscene developers from general household commonsense,
# LLM-assisted, organised by everyday object categories. It is NOT derived from any benchmark's
# annotations, object lists or evaluation data. Every place is commonsense, written by hand.
# Spellings only (names, not places) were checked against public scene-dataset vocabularies so
# that real scene graphs' names are covered: AI2-THOR / ProcTHOR object types
# (https://ai2thor.allenai.org/ithor/documentation/objects/object-types: CounterTop, ShelvingUnit,
# SinkBasin, BathtubBasin, StoveBurner, GarbageCan, LaundryHamper, HandTowelHolder,
# ToiletPaperHanger, TVStand ...; CamelCase is split by the matcher), and the receptacle names of
# the HSSD / ReplicaCAD receptacle configs (https://huggingface.co/datasets/ai-habitat).
#
# Licence: MIT (same as the tidyscene project).
version: 1
rooms: [kitchen, bathroom, bedroom, living_room, dining_room, home_office, childs_room, playroom, closet, corridor, lobby, garage, utility_room, laundry_room, pantry_room, storage_room, exercise_room, television_room, garden_shed, patio]

# Other names of the rooms above (a scene's room phrase, instance suffix dropped; a room is also
# found by its rightmost sub-phrase: upstairs_bathroom -> bathroom).
room_synonyms:
  # kitchen, dining, living
  kitchenette: kitchen
  galley: kitchen
  galley_kitchen: kitchen
  open_plan_kitchen: kitchen
  kitchen_diner: kitchen
  scullery: utility_room
  back_kitchen: utility_room
  dining: dining_room
  dining_area: dining_room
  dinning_room: dining_room
  breakfast_room: dining_room
  living: living_room
  living_area: living_room
  lounge: living_room
  sitting_room: living_room
  drawing_room: living_room
  parlor: living_room
  parlour: living_room
  front_room: living_room
  family_room: living_room
  great_room: living_room
  sunroom: living_room
  sun_room: living_room
  conservatory: living_room
  reading_room: living_room
  library: living_room
  music_room: living_room
  tv_room: television_room
  den: television_room
  media_room: television_room
  home_theater: television_room
  home_theatre: television_room
  home_cinema: television_room
  cinema_room: television_room
  games_room: playroom
  game_room: playroom
  rumpus_room: playroom
  # bedrooms, children
  master_bedroom: bedroom
  primary_bedroom: bedroom
  main_bedroom: bedroom
  guest_bedroom: bedroom
  guest_room: bedroom
  spare_room: bedroom
  spare_bedroom: bedroom
  teen_room: bedroom
  bed_room: bedroom
  kids_room: childs_room
  kids_bedroom: childs_room
  child_room: childs_room
  children_room: childs_room
  childrens_room: childs_room
  childrens_bedroom: childs_room
  boys_room: childs_room
  girls_room: childs_room
  nursery: childs_room
  baby_room: childs_room
  play_room: playroom
  dressing_room: closet
  walk_in_closet: closet
  walk_in_wardrobe: closet
  wardrobe_room: closet
  # bathrooms
  bath: bathroom
  washroom: bathroom
  ensuite: bathroom
  en_suite: bathroom
  ensuite_bathroom: bathroom
  master_bathroom: bathroom
  primary_bathroom: bathroom
  main_bathroom: bathroom
  family_bathroom: bathroom
  guest_bathroom: bathroom
  shower_room: bathroom
  wet_room: bathroom
  powder_room: bathroom
  half_bath: bathroom
  half_bathroom: bathroom
  toilet: bathroom
  toilet_room: bathroom
  restroom: bathroom
  lavatory: bathroom
  wc: bathroom
  water_closet: bathroom
  # work and study
  office: home_office
  study: home_office
  study_room: home_office
  office_room: home_office
  workroom: home_office
  work_room: home_office
  computer_room: home_office
  studio: home_office
  art_studio: home_office
  craft_room: home_office
  sewing_room: home_office
  # circulation and entrance
  hallway: corridor
  hall: corridor
  passage: corridor
  passageway: corridor
  landing: corridor
  stairs: corridor
  staircase: corridor
  stairway: corridor
  stairwell: corridor
  entryway: lobby
  entrance: lobby
  entrance_hall: lobby
  entry: lobby
  foyer: lobby
  vestibule: lobby
  porch: lobby
  mudroom: lobby
  mud_room: lobby
  boot_room: lobby
  cloakroom: lobby
  # utility, laundry, storage
  laundry: laundry_room
  laundry_area: laundry_room
  laundry_closet: laundry_room
  utility: utility_room
  utility_area: utility_room
  utility_closet: utility_room
  pantry: pantry_room
  larder: pantry_room
  walk_in_pantry: pantry_room
  storage: storage_room
  storeroom: storage_room
  store_room: storage_room
  storage_closet: storage_room
  box_room: storage_room
  junk_room: storage_room
  attic: storage_room
  loft: storage_room
  basement: storage_room
  cellar: storage_room
  crawl_space: storage_room
  # garage, workshop, garden, exercise
  carport: garage
  workshop: garage
  work_shop: garage
  shed: garden_shed
  tool_shed: garden_shed
  potting_shed: garden_shed
  outbuilding: garden_shed
  greenhouse: garden_shed
  garden: patio
  yard: patio
  backyard: patio
  back_yard: patio
  front_yard: patio
  deck: patio
  terrace: patio
  balcony: patio
  veranda: patio
  verandah: patio
  courtyard: patio
  outdoor: patio
  outdoors: patio
  gym: exercise_room
  home_gym: exercise_room
  fitness_room: exercise_room
  workout_room: exercise_room

# Receptacle head words that say little alone: in a compound they yield to a distinctive
# qualifier (media_shelf -> tv_stand) or else mean this generic kind (hall_cupboard -> cabinet);
# they are also the receptacle words beside which a qualifier alone names a kind
# (media_storage_unit -> tv_stand, but a bare mirror is no bathroom cabinet).
generic_heads: {cupboard: cabinet, cupboards: cabinet, cabinet: cabinet, cabinets: cabinet, drawer: cabinet, shelf: shelf, shelves: shelf, shelving: shelf, storage_unit: cabinet, storage_cabinet: cabinet, storage_box: storage_box, box: storage_box, bin: storage_box, basket: storage_box, crate: storage_box, locker: cabinet, wall_unit: cabinet, shelving_unit: shelf, shelf_unit: shelf, chest: storage_box, storage_container: storage_box, unit: cabinet, storage: storage_box, rack: shelf, stand: table, holder: storage_box, organizer: storage_box, organiser: storage_box, cart: table, trolley: table, caddy: storage_box, tray: storage_box, station: table, center: cabinet, centre: cabinet, cubby: shelf, cubbies: shelf, hooks: coat_rack, hook: coat_rack, closet: wardrobe}

# Words that never identify a receptacle kind on their own (sizes, positions, materials).
# Scene "receptacles" nothing is put away on or in (wall hangings, screens, lamps, fixtures):
# they have no kind, so the table gives them no credit, also when a word of theirs is a
# distinctive qualifier of a real kind (mirror of mirror_cabinet, tv of tv_stand).
# Parts of a kind (knowledge.py: "Parts of a kind"): a place "kitchen/kitchen_cabinet:lower"
# prefers that part; every other part of the kind gets DECAY times its credit. A scene
# receptacle's part comes from its spelling, else its words (last word first).
receptacle_parts:
  kitchen_cabinet:
    spellings:
      upper: [top_cabinet, upper_cabinet, wall_cabinet, top_cabinets, upper_cabinets, wall_cabinets, wall_cupboard, glassware_cabinet, dish_cabinet, crockery_cupboard]
      lower: [bottom_cabinet, bottom_cabinet_no_top, lower_cabinet, base_cabinet, under_sink_kitchen_cabinet, lower_cabinets, base_cabinets, bottom_cabinets, base_unit, pot_drawer, pan_drawer]
      drawer: [kitchen_drawer, cutlery_drawer, utensil_drawer, kitchen_drawers]
    words:
      upper: [top, upper, wall, overhead]
      lower: [bottom, lower, base, under, floor]
      drawer: [drawer, drawers]
not_receptacles: [mirror, wall_mirror, picture, picture_frame, painting, poster, artwork, wall_art, photo, photograph, tv, television, standing_tv, wall_mounted_tv, wall_tv, tv_screen, monitor, computer_monitor, screen, projector_screen, floor_lamp, table_lamp, lamp, desk_lamp, standing_lamp, ceiling_lamp, chandelier, light, ceiling_light, range_hood, extractor_hood, window, door, curtain, curtains, blinds, radiator, heater, ceiling_fan, fan, thermostat, clock, wall_clock, plant, potted_plant, houseplant, rug, carpet, doormat]
qualifier_stopwords: [small, large, big, tall, low, high, short, long, wide, narrow, top, bottom, upper, lower, left, right, middle, center, centre, corner, wall, wooden, wood, metal, glass, plastic, white, black, grey, gray, brown, open, built, in, under, over, on, of, the, and, with, double, single, mini, old, new, modern, antique, vintage, round, square, little, main, side, front, back, wicker, folding, portable, standing, floating, hanging, mounted, free, style, set]

# Kinds that stand in for each other at GENERIC credit (a linen cupboard is not a bathroom
# cabinet, but it is near one).
related:
  linen_cabinet: [bathroom_cabinet, wardrobe]
  cleaning_cabinet: [cabinet, garage_shelf]
  wine_rack: [bar_cabinet, sideboard]
  key_rack: [coat_rack, console_table]
  potting_bench: [workbench, garden_storage]
  garden_storage: [garage_shelf, storage_box]
  printer_stand: [desk]
  craft_table: [desk, table]
  barbecue: [garden_storage]

# State modifiers (module docstring of tidyscene/prior/knowledge.py): the word is taken out of
# the category, the rest is matched, and the first rule whose family (patterns over the entry's
# own places) fits rewrites the entry's places.
modifiers:
  dirty:
    words: [dirty, used, worn, soiled, muddy, sweaty, stained, smelly, unwashed, greasy, filthy, grubby, mucky, grimy]
    rules:
      - family: ["*/laundry_basket"]  # clothes and linen
        first: [laundry_room/laundry_basket, "*/laundry_basket", laundry_room/washer, "*/washer"]
      - family: ["*/dishwasher", "*/dish_rack", kitchen/stove, kitchen/oven, kitchen/utensil_holder, kitchen/knife_block]  # dishes, cutlery, cookware
        first: [kitchen/dishwasher, kitchen/sink, "*/dishwasher", "*/sink"]
  clean:
    words: [clean, washed, laundered, folded, ironed, freshly_washed]
    rules:
      - family: ["*/laundry_basket"]
        drop: [laundry_basket, washer, dryer]
      - family: ["*/dishwasher", "*/dish_rack"]
        drop: [dishwasher, sink, dish_rack]
  spare:
    words: [spare, extra, new, unopened, backup, replacement, sealed, unused, boxed, reserve, stockpiled, refill]
    rules:
      - family: ["*/bed", "*/towel_rack"]  # bedding and towels: the linen cupboard, not the bed or rail
        drop: [bed, towel_rack, laundry_basket, washer, sofa, armchair]
        first: ["*/linen_cabinet", corridor/linen_cabinet, bathroom/linen_cabinet]
        last: [closet/shelf, storage_room/shelf]
      - family: ["*/*"]  # everything else: not the in-use spot
        drop: [toilet, sink, bathtub, bed, towel_rack, coffee_machine, stove, dish_rack, dishwasher, laundry_basket, washer, sofa, armchair, carpet]
        last: [storage_room/shelf, storage_room/storage_box]
  frozen:
    words: [frozen, deep_frozen]
    rules:
      - family: ["*/fridge", "*/freezer", "*/bread_bin", "pantry_room/*"]  # food
        first: [kitchen/freezer, "*/freezer"]
  opened:
    words: [opened, unfinished, half_full, half_empty, unsealed]
    rules:
      - family: ["*/fridge"]  # food that keeps in the fridge once open
        first: [kitchen/fridge]
  leftover:
    words: [leftover, leftovers, half_eaten, partly_eaten, partially_eaten, uneaten, cooked]
    rules:
      - family: ["*/fridge", "*/freezer", "*/bread_bin", "pantry_room/*", "*/spice_rack"]  # food
        first: [kitchen/fridge]
  empty:
    words: [empty, emptied, used_up, finished]
    rules:
      - family: ["*/dishwasher", "*/dish_rack"]  # reusable containers: an empty mug is a mug
        keep: true
      - family: ["*/*"]  # packaging, by its container word
        containers: {bottle: empty_bottle, bottles: empty_bottle, jug: empty_bottle, can: empty_can, cans: empty_can, tin: empty_can, tins: empty_can, carton: empty_carton, cartons: empty_carton, box: empty_carton, boxes: empty_carton, packet: food_wrapper, bag: food_wrapper, wrapper: food_wrapper, pouch: food_wrapper, sachet: food_wrapper, jar: empty_jar, jars: empty_jar, tub: empty_jar, pot: empty_jar, container: empty_jar, tube: empty_jar, roll: cardboard_waste, tubes: empty_jar}
      - family: ["*/fridge", "*/freezer", "*/bread_bin", "pantry_room/*", "*/spice_rack", bathroom/bathtub]  # a used-up consumable
        replace: empty_carton

receptacles:
  # --- kitchen ---
  fridge: [fridge, refrigerator, mini_fridge, beverage_fridge, drinks_fridge, fridge_door, fridge_shelf, fridge_drawer, crisper_drawer, refrigerators, fridges, fridge_freezer, refrigerator_freezer, french_door_refrigerator, side_by_side_refrigerator, refrigerator_shelf, refrigerator_drawer, refrigerator_door, fridge_compartment, icebox, ice_box, under_counter_fridge, undercounter_fridge, larder_fridge, built_in_fridge]
  freezer: [freezer, chest_freezer, deep_freezer, freezer_drawer, freezer_compartment, upright_freezer, freezers, garage_freezer, freezer_chest, basement_freezer, freezer_section, freezer_shelf, freezer_door, ice_cream_freezer, upright_freezer_drawer]
  kitchen_cabinet: [kitchen_cabinet, top_cabinet, bottom_cabinet, bottom_cabinet_no_top, upper_cabinet, lower_cabinet, wall_cabinet, base_cabinet, cupboard, kitchen_cupboard, kitchen_drawer, cutlery_drawer, pantry, pantry_shelf, pantry_cabinet, larder, food_cupboard, corner_cabinet, under_sink_kitchen_cabinet, kitchen_cabinets, kitchen_cupboards, cupboards, upper_cabinets, lower_cabinets, wall_cabinets, base_cabinets, top_cabinets, bottom_cabinets, kitchen_unit, kitchen_units, base_unit, wall_cupboard, tall_kitchen_cabinet, larder_cupboard, larder_unit, pull_out_pantry, pantry_cupboard, pantry_unit, pantry_closet, walk_in_pantry, pantry_drawer, utensil_drawer, pot_drawer, pan_drawer, kitchen_drawers, kitchen_storage, dish_cabinet, crockery_cupboard, glassware_cabinet, baking_cabinet, cereal_cupboard, tin_cupboard]
  counter: [counter, countertop, counter_top, kitchen_counter, kitchen_countertop, island, kitchen_island, worktop, breakfast_bar, bar_counter, kitchen_worktop, counters, countertops, kitchen_counters, counter_tops, peninsula, kitchen_peninsula, prep_counter, butcher_block, kitchen_cart, kitchen_trolley, island_counter, work_surface, kitchenette_counter]
  sink: [sink, kitchen_sink, bathroom_sink, basin, washbasin, wash_basin, hand_basin, utility_sink, laundry_sink, sink_basin, sinks, double_sink, farmhouse_sink, bar_sink, prep_sink, pedestal_sink, vanity_sink, kitchen_sink_basin, bathroom_sink_basin, wash_basin_unit]
  stove: [stove, stovetop, stove_top, cooktop, range, cooker, hob, oven_top, gas_stove, electric_stove, induction_hob, burner, stove_burner, stove_burners, range_top, rangetop, gas_range, electric_range, kitchen_range, aga, range_cooker, stoves, cooker_hob]
  oven: [oven, wall_oven, convection_oven, built_in_oven, ovens, double_oven, steam_oven, range_oven, oven_drawer]
  microwave: [microwave, microwave_oven, microwave_drawer, countertop_microwave, over_range_microwave, microwaves]
  dishwasher: [dishwasher, dish_washer, dishwasher_rack, dishwashers, dishwasher_drawer, dishwasher_basket]
  coffee_machine: [coffee_machine, coffee_maker, espresso_machine, coffee_station, coffee_bar, coffee_corner, espresso_maker, coffeemaker, coffee_station_counter]
  dish_rack: [dish_rack, dish_drainer, dish_drying_rack, draining_board, drainboard, dish_racks, drying_board, dish_drainer_rack, plate_rack_kitchen]
  bread_bin: [bread_bin, bread_box, breadbox, bread_drawer, bread_crock]
  spice_rack: [spice_rack, spice_drawer, spice_shelf, spice_carousel, spice_cabinet, spice_organizer, spice_organiser, spice_tray, spice_cupboard, herb_rack]
  knife_block: [knife_block, knife_rack, knife_holder, magnetic_knife_strip, knife_strip]
  utensil_holder: [utensil_holder, utensil_crock, utensil_jar, utensil_pot, utensil_rack, utensil_caddy, cooking_utensil_holder, utensil_container, spoon_holder]
  compost_bin: [compost_bin, compost_caddy, food_waste_bin, compost_pail, compost_container, kitchen_compost, food_recycling_bin, compost_crock]
  wine_rack: [wine_rack, wine_racks, wine_shelf, wine_cabinet, wine_storage, wine_cellar_rack, bottle_rack, wine_holder, wine_fridge, wine_cooler, wine_chiller, wine_cellar, wine_cupboard]
  # --- dining / living ---
  dining_table: [dining_table, dinner_table, dining_room_table, dining_tables, extendable_dining_table, dining_room_tables]
  kitchen_table: [kitchen_table, breakfast_table, breakfast_nook, kitchen_tables, eat_in_table]
  table: [table, round_table, folding_table, center_table, centre_table, low_table, tables, patio_table, garden_table, outdoor_table, picnic_table, trestle_table, occasional_table_large]
  sideboard: [sideboard, buffet, buffet_table, credenza, china_cabinet, hutch, display_cabinet, curio_cabinet, vitrine, sideboards, buffet_cabinet, welsh_dresser, display_cupboard, glass_cabinet, china_hutch, server_table]
  bar_cabinet: [bar_cabinet, bar_cart, drinks_cabinet, liquor_cabinet, drinks_trolley, home_bar, bar_cart_trolley, drinks_cupboard, drinks_cart, liquor_cupboard, bar_unit, cocktail_cabinet, mini_bar, minibar]
  sofa: [sofa, couch, settee, loveseat, love_seat, sectional, sectional_sofa, futon, chaise_longue, chaise, divan, sofas, couches, chesterfield, sleeper_sofa, l_shaped_sofa, corner_sofa, two_seater_sofa, three_seater_sofa, modular_sofa, sofa_bed_couch, daybed_sofa]
  armchair: [armchair, arm_chair, sofa_chair, recliner, reclining_chair, lounge_chair, easy_chair, accent_chair, rocking_chair, wingback_chair, club_chair, bean_bag, beanbag, armchairs, wing_chair, papasan, glider, nursing_chair, reading_chair, tub_chair, swivel_armchair, egg_chair]
  coffee_table: [coffee_table, cocktail_table, living_room_table, coffee_tables, lift_top_coffee_table]
  side_table: [side_table, end_table, accent_table, lamp_table, nesting_table, nest_of_tables, sofa_side_table, side_tables, end_tables, c_table, drinks_table, occasional_table, pedestal_table]
  tv_stand: [tv_stand, tv_unit, tv_cabinet, tv_console, tv_table, television_stand, media_console, media_cabinet, media_unit, media_stand, entertainment_center, entertainment_centre, entertainment_unit, av_cabinet, tv_stands, media_shelf, media_center, media_centre, media_storage, media_cupboard, av_unit, av_rack, tv_shelf, tv_cupboard, tv_bench, tv_sideboard, tv_credenza, television_cabinet, television_unit, television_console, tv_wall_unit, entertainment_cabinet, entertainment_console, entertainment_stand, dvd_shelf, dvd_rack, cd_rack, game_console_stand, television_table]
  speaker_system: [speaker_system, loudspeaker, speaker, speakers, sound_system, stereo, stereo_system, hifi, hi_fi, soundbar]
  mantelpiece: [mantelpiece, mantel, mantle, mantel_shelf, fireplace_mantel, fireplace, mantlepiece, mantel_piece, mantle_shelf, fireplace_shelf, chimney_piece]
  piano: [piano, upright_piano, grand_piano, digital_piano, piano_top]
  instrument_stand: [instrument_stand, guitar_stand, guitar_hanger, music_stand, keyboard_stand]
  plant_stand: [plant_stand, plant_shelf, planter_stand, flower_stand, plant_table, plant_stands, plant_ladder, plant_rack, planter_box, indoor_planter]
  windowsill: [windowsill, window_sill, window_ledge, window_seat, window_sills, windowsills, bay_window]
  # --- shelves & generic storage ---
  bookshelf: [bookshelf, bookcase, book_shelf, book_case, bookshelves, library_shelf, bookshelves_unit, bookcases, book_rack, library_bookcase, barrister_bookcase, kids_bookshelf, childrens_bookshelf, bookshelf_cabinet, book_nook, wall_bookshelf]
  shelf: [shelf, shelves, shelving, shelving_unit, shelf_unit, wall_shelf, floating_shelf, open_shelf, display_shelf, ledge, etagere, cubby, cubbies, cube_storage, kitchen_shelf, bathroom_shelf, closet_shelf, shelf_rack, wall_shelves, corner_shelf, ladder_shelf, cube_shelf, cubby_shelf, cubby_storage, cube_organizer, cube_organiser, kallax, storage_cubes, cubbyhole, cubby_hole, storage_cubby, cubby_unit, picture_ledge, display_unit, glass_shelf, shelves_unit, open_shelving, bracket_shelf, wall_rack, gym_shelf, gym_storage]
  # `cabinet` alone is ambiguous (kitchen, bathroom or storage): its own generic kind, listed as a place next to specific cabinets.
  cabinet: [cabinet, storage_cabinet, tall_cabinet, wall_unit, cabinet_drawer, drawer, drawer_unit, locker, cabinets, storage_cupboard, tall_cupboard, cabinet_unit, storage_unit, accent_cabinet, storage_drawers, plastic_drawers, drawer_cabinet, cupboard_unit, multi_drawer_unit]
  cleaning_cabinet: [cleaning_cabinet, cleaning_cupboard, cleaning_closet, broom_cupboard, broom_closet, utility_cupboard, utility_closet, utility_cabinet, janitor_closet, janitorial_closet, mop_cupboard, mop_closet, cleaning_supplies_cabinet, cleaning_storage, housekeeping_closet, supply_closet, under_stairs_cupboard, understairs_cupboard, under_stairs_storage, vacuum_cupboard, hoover_cupboard]
  storage_box: [storage_box, bin, storage_bin, box, plastic_bin, plastic_box, tote, storage_tote, crate, storage_crate, cardboard_box, trunk, storage_trunk, file_box, archive_box, underbed_storage, under_bed_box, storage_boxes, storage_basket, storage_baskets, blanket_box, blanket_chest, hope_chest, storage_ottoman, ottoman_storage, underbed_drawer, under_bed_drawer, storage_container, storage_bag, vacuum_storage_bag]
  safe: [safe, lockbox, lock_box, strongbox, cash_box, wall_safe, gun_safe, document_safe]
  # --- bathroom ---
  bathroom_cabinet: [bathroom_cabinet, medicine_cabinet, vanity, vanity_unit, vanity_cabinet, bathroom_vanity, mirror_cabinet, mirrored_cabinet, under_sink_cabinet, bathroom_drawer, bathroom_cupboard, bathroom_cabinets, vanity_sink_cabinet, sink_vanity, double_vanity, vanity_drawer, bathroom_vanity_unit, bathroom_mirror_cabinet, medicine_chest, medicine_cupboard, bathroom_storage, bathroom_storage_unit, bathroom_tall_cabinet, bathroom_wall_cabinet, over_toilet_storage, over_toilet_cabinet, first_aid_cabinet, wash_stand, washstand]
  linen_cabinet: [linen_cabinet, linen_cupboard, linen_closet, airing_cupboard, linen_press, linen_tower, towel_cabinet, towel_cupboard, towel_closet, towel_shelf, linen_shelf, linen_storage, bedding_closet, bedding_cupboard]
  bathtub: [bathtub, bath_tub, tub, bath, shower, shower_stall, shower_cubicle, shower_tray, shower_caddy, shower_shelf, shower_niche, bathtub_ledge, bathtubs, bathtub_basin, bath_basin, soaking_tub, clawfoot_tub, bath_shower, walk_in_shower, shower_enclosure, shower_area, wet_room, shower_bench, shower_seat, bath_caddy, bath_rack, bath_shelf, tub_ledge, shower_ledge, shower_organizer, shower_basket, shower_rack]
  toilet: [toilet, toilet_tank, toilet_cistern, cistern, toilet_top, wc, toilets, water_closet, toilet_seat, toilet_lid, toilet_bowl, toilet_paper_hanger, toilet_paper_holder, toilet_roll_holder, loo]
  towel_rack: [towel_rack, towel_rail, towel_bar, towel_hook, towel_holder, towel_ring, heated_towel_rail, towel_ladder, towel_bars, towel_rails, towel_stand, towel_tree, robe_hook, towel_hooks, towel_warmer, towel_radiator, hand_towel_holder, towel_holders]
  # --- bedroom / clothes ---
  bed: [bed, double_bed, single_bed, twin_bed, queen_bed, king_bed, bunk_bed, loft_bed, daybed, guest_bed, sofa_bed, mattress, crib, cot, bassinet, kids_bed, toddler_bed, beds, bed_frame, four_poster_bed, canopy_bed, platform_bed, divan_bed, cabin_bed, trundle_bed, murphy_bed, waterbed, cradle, moses_basket, travel_cot, double_beds]
  nightstand: [nightstand, night_stand, bedside_table, bedside_cabinet, night_table, bedside, bedside_drawer, nightstands, bedside_tables, night_tables, bedside_shelf, bedside_chest, bedside_unit, nightstands_drawer, headboard_shelf]
  wardrobe: [wardrobe, closet, armoire, clothes_closet, walk_in_closet, built_in_wardrobe, clothes_rail, clothes_rack, clothing_rack, garment_rack, hanging_rail, coat_closet, hall_closet, wardrobes, closets, closet_rod, closet_rail, hanging_closet, reach_in_closet, built_in_closet, closet_system, closet_organizer, fitted_wardrobe, double_wardrobe, wardrobe_closet, clothes_cupboard, garment_closet, hanging_wardrobe, clothes_wardrobe, hall_wardrobe, coat_cupboard, coat_cabinet, cloakroom_cupboard, closet_shelving, clothes_storage]
  dresser: [dresser, chest_of_drawers, chest, drawers, bureau, tallboy, lowboy, dressing_table, makeup_table, makeup_vanity, vanity_table, dressers, chest_of_drawer, drawer_chest, dresser_drawer, bedroom_dresser, highboy, dressing_chest, clothes_drawer, clothes_drawers, sock_drawer, underwear_drawer]
  jewelry_box: [jewelry_box, jewellery_box, jewelry_tray, jewellery_tray, jewelry_stand, jewelry_organizer, trinket_box, ring_dish, jewelry_armoire, jewellery_cabinet, jewellery_stand, ring_holder, earring_holder, jewelry_dish, jewellery_dish, jewelry_drawer, jewelry_holder]
  changing_table: [changing_table, changing_unit, baby_changer, changing_station, diaper_station, changing_tables, baby_changing_table, nappy_changing_unit, changing_dresser]
  # --- office ---
  desk: [desk, writing_desk, computer_desk, office_desk, study_desk, standing_desk, desk_drawer, secretary_desk, study_table, writing_table, desks, work_desk, home_office_desk, corner_desk, l_shaped_desk, gaming_desk, kids_desk, childs_desk, laptop_desk, desk_hutch, roll_top_desk, bureau_desk, writing_bureau, workstation, desk_return, computer_table, homework_desk]
  office_chair: [office_chair, desk_chair, computer_chair, swivel_chair, gaming_chair, task_chair, office_chairs, ergonomic_chair]
  filing_cabinet: [filing_cabinet, file_cabinet, file_drawer, filing_drawer, pedestal_drawer, file_organizer, file_cabinets, filing_cabinets, lateral_file, file_pedestal, mobile_pedestal, document_cabinet, filing_drawers, office_cabinet, office_drawer]
  printer_stand: [printer_stand, printer_table, printer_cart, printer_shelf, printer_cabinet, printer_station]
  craft_table: [craft_table, craft_desk, hobby_table, hobby_bench, art_table, sewing_table, craft_station, drawing_table, drafting_table, art_desk, crafting_table, kids_table, activity_table, play_table, childrens_table]
  # --- seating & misc furniture ---
  chair: [chair, dining_chair, kitchen_chair, side_chair, folding_chair, wooden_chair, plastic_chair, chairs, dining_chairs, high_back_chair]
  stool: [stool, bar_stool, counter_stool, step_stool, footstool, foot_stool, ottoman, pouf, pouffe, footrest, stools, bar_stools, ottomans, poufs]
  bench: [bench, storage_bench, entryway_bench, hall_bench, bed_bench, bench_seat, benches, hallway_bench, window_bench, entry_bench, bench_with_storage, bedroom_bench]
  console_table: [console_table, hall_table, hallway_table, entry_table, entryway_table, sofa_table, hall_console, console_tables, hallway_console, entrance_table, foyer_table, telephone_table]
  # --- entrance ---
  shoe_rack: [shoe_rack, shoe_shelf, shoe_cabinet, shoe_bench, shoe_organizer, shoe_stand, shoe_storage, boot_tray, boot_rack, shoe_racks, shoe_shelves, shoe_cupboard, shoe_storage_bench, boot_bench, mudroom_bench, shoe_tray, shoe_tower, shoe_organiser, sneaker_rack, shoe_bin, shoe_basket, shoe_closet, shoe_cubby]
  coat_rack: [coat_rack, coat_stand, coat_hook, hook, hooks, wall_hook, hat_rack, hat_stand, hall_tree, coat_hanger_rack, coat_racks, coat_hooks, coat_pegs, peg_rail, hook_rail, hat_and_coat_rack, coat_tree, hallstand, hall_stand, entryway_hooks, wall_hooks, wall_pegs, over_door_hooks, door_hooks, door_hook, clothes_hook, hook_rack, hanging_hooks, coat_peg]
  key_rack: [key_rack, key_hook, key_hooks, key_holder, key_box, key_cabinet, key_bowl, key_tray, key_board, key_dish]
  umbrella_stand: [umbrella_stand, umbrella_holder, umbrella_bin, umbrella_rack, umbrella_basket, umbrella_pot]
  # --- laundry / utility ---
  washer: [washer, washing_machine, clothes_washer, washer_dryer, laundry_machine, washing_machines, front_loader, top_loader, washer_machine, laundry_washer, washers]
  dryer: [dryer, tumble_dryer, clothes_dryer, drying_rack, clothes_drying_rack, clothes_horse, airer, clothes_airer, clothesline, dryers, tumble_drier, dryer_machine, drying_cabinet, heated_airer, clothes_line, washing_line, drying_line, rotary_dryer, laundry_drying_rack, wall_drying_rack, ceiling_airer]
  laundry_basket: [laundry_basket, hamper, laundry_hamper, clothes_hamper, laundry_bin, laundry_bag, dirty_clothes_basket, basket, wicker_basket, laundry_baskets, dirty_laundry_basket, laundry_tub, clothes_basket, washing_basket, linen_basket, hamper_basket, laundry_sorter, laundry_cart, hampers, laundry_hampers, laundry_box]
  ironing_board: [ironing_board, ironing_table, ironing_station, iron_board]
  # --- children ---
  toy_box: [toy_box, toy_chest, toy_bin, toy_basket, toy_storage, toy_organizer, toy_shelf, toy_crate, toy_boxes, toy_cabinet, toy_cubby, toy_rack, toy_cupboard, toy_drawer, toy_drawers, toy_trunk, toy_storage_unit, toy_organiser, toy_bins, toy_shelves, toy_baskets]
  # --- waste ---
  trash_can: [trash_can, garbage_can, waste_bin, wastebasket, waste_basket, trash_bin, garbage_bin, rubbish_bin, dustbin, pedal_bin, trash, garbage, kitchen_bin, wastepaper_basket, trashcan, trash_cans, garbage_pail, waste_can, rubbish_can, swing_bin, sensor_bin, bathroom_bin, office_bin, paper_bin, litter_bin, wheelie_bin, outdoor_bin, garbage_bins, waste_container, trash_container, garbage_container, bin_kitchen]
  recycling_bin: [recycling_bin, recycle_bin, recycling_box, recycling_can, recycling, recycling_crate, paper_recycling, recycling_bins, recycling_container, recycling_basket, recycling_bag, glass_recycling, recycling_station, sorting_bin, recycle_box]
  # --- garage / tools / exercise ---
  workbench: [workbench, work_bench, tool_bench, work_table, garage_workbench, workbenches, work_benches, workshop_bench, carpentry_bench, woodworking_bench]
  potting_bench: [potting_bench, potting_table, potting_station, planting_table, gardening_table, seed_bench, greenhouse_bench, greenhouse_shelf]
  tool_cabinet: [tool_cabinet, tool_chest, toolbox, tool_box, tool_drawer, tool_drawers, pegboard, tool_wall, tool_rack, tool_board, tool_shelf, tool_storage, tool_hooks, tool_organizer, tool_organiser, tool_pegboard, peg_board, garage_pegboard, tool_cart, tool_trolley, tool_locker, slatwall, tool_cupboard, tool_chests, toolboxes]
  garage_shelf: [garage_shelf, garage_shelving, garage_cabinet, utility_shelf, metal_shelf, wire_shelf, storage_rack, storage_shelf, heavy_duty_shelf, garage_rack, garage_storage, overhead_storage, ceiling_rack, garage_shelves, storage_shelves, basement_shelf, shelving_rack, metal_rack, utility_rack, boltless_shelving, storage_shelving, garage_shelving_unit]
  garden_storage: [garden_storage, garden_storage_box, garden_box, deck_box, outdoor_storage_box, outdoor_storage, garden_chest, patio_storage, cushion_box, garden_cabinet, shed_storage, garden_shed, tool_shed, storage_shed]
  barbecue: [barbecue, bbq, bbq_grill, barbecue_grill, outdoor_grill, smoker_grill, outdoor_kitchen]
  bike_rack: [bike_rack, bicycle_rack, bike_hook, bike_stand, bike_storage, bicycle_stand, bike_wall_mount, bicycle_hook, bike_hanger, bike_shelter]
  treadmill: [treadmill, running_machine, treadmills, walking_pad]
  exercise_machine: [exercise_machine, exercise_bike, stationary_bike, spin_bike, elliptical, elliptical_trainer, rowing_machine, rower, home_gym, weight_bench, workout_bench, gym_machine, cross_trainer, multi_gym, peloton, bench_press, rowing_machine_gym, exercise_bench]
  weight_rack: [weight_rack, dumbbell_rack, kettlebell_rack, gym_rack, exercise_rack, plate_rack, weights_rack, barbell_rack, weight_tree, squat_rack, power_rack, weight_stand, dumbbell_stand, weight_storage]
  carpet: [carpet, rug, area_rug, floor_mat, mat, doormat, door_mat, runner_rug, floor, play_mat, rugs, carpets, floor_rug, playmat, kitchen_mat, entrance_mat, floor_space, ground, tatami]

objects:
  # ===== dairy, eggs and chilled food =====
  milk: {aliases: [milk_carton, milk_bottle, milk_jug, whole_milk, skim_milk, semi_skimmed_milk, oat_milk, almond_milk, soy_milk, plant_milk, carton_of_milk], places: [kitchen/fridge]}
  cream: {aliases: [heavy_cream, whipping_cream, single_cream, double_cream, sour_cream, creme_fraiche, coffee_creamer, half_and_half], places: [kitchen/fridge]}
  butter: {aliases: [butter_stick, butter_block, margarine, butter_tub, spreadable_butter, butter_dish], places: [kitchen/fridge, kitchen/counter]}
  cheese: {aliases: [cheese_block, cheddar, mozzarella, parmesan, brie, gouda, feta, cheese_wedge, sliced_cheese, grated_cheese, shredded_cheese], places: [kitchen/fridge]}
  cream_cheese: {aliases: [cream_cheese_tub, soft_cheese, cottage_cheese, ricotta, mascarpone], places: [kitchen/fridge]}
  yogurt: {aliases: [yoghurt, yogurt_cup, yogurt_pot, greek_yogurt, yogurt_tub, drinking_yogurt], places: [kitchen/fridge]}
  egg: {aliases: [eggs, egg_carton, egg_box, dozen_eggs, carton_of_eggs], places: [kitchen/fridge, kitchen/counter]}
  tofu: {aliases: [tofu_block, tempeh, silken_tofu], places: [kitchen/fridge]}
  hummus: {aliases: [hummus_tub, houmous, dip, guacamole, salsa_dip, tzatziki], places: [kitchen/fridge]}
  deli_meat: {aliases: [ham, sliced_ham, salami, pepperoni, turkey_slices, cold_cuts, luncheon_meat, prosciutto, chorizo], places: [kitchen/fridge]}
  leftovers: {aliases: [leftover_food, leftover_container, leftover_pizza, cooked_rice, meal_prep_container], places: [kitchen/fridge]}
  fresh_pasta: {aliases: [fresh_ravioli, gnocchi, fresh_noodles], places: [kitchen/fridge]}
  pudding: {aliases: [pudding_cup, custard, jelly_cup, jello, mousse, dessert_pot], places: [kitchen/fridge]}
  cake: {aliases: [birthday_cake, cheesecake, cake_slice, cupcake, cream_cake, pie, tart], places: [kitchen/fridge, kitchen/counter]}
  sandwich: {aliases: [wrap, sub_sandwich, burrito, packed_lunch], places: [kitchen/fridge]}
  salad: {aliases: [salad_bowl, bagged_salad, salad_mix, coleslaw, potato_salad], places: [kitchen/fridge]}
  soup: {aliases: [fresh_soup, soup_container, broth_carton], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  pizza_dough: {aliases: [pastry_dough, puff_pastry, cookie_dough, pie_crust], places: [kitchen/fridge, kitchen/freezer]}
  # ===== meat and fish =====
  chicken: {aliases: [raw_chicken, chicken_breast, chicken_thighs, chicken_wings, whole_chicken, poultry], places: [kitchen/fridge, kitchen/freezer]}
  beef: {aliases: [steak, ground_beef, minced_beef, mince, beef_mince, roast_beef, hamburger_patty, burger_patties], places: [kitchen/fridge, kitchen/freezer]}
  pork: {aliases: [pork_chop, pork_loin, pulled_pork, ribs, pork_belly], places: [kitchen/fridge, kitchen/freezer]}
  lamb: {aliases: [lamb_chop, lamb_leg, mutton], places: [kitchen/fridge, kitchen/freezer]}
  bacon: {aliases: [bacon_pack, streaky_bacon, bacon_rashers], places: [kitchen/fridge]}
  sausage: {aliases: [sausages, hot_dog, frankfurter, bratwurst, hot_dogs], places: [kitchen/fridge, kitchen/freezer]}
  turkey: {aliases: [ground_turkey, turkey_breast, whole_turkey], places: [kitchen/fridge, kitchen/freezer]}
  fish: {aliases: [fish_fillet, raw_fish, salmon, salmon_fillet, cod, tuna_steak, trout, tilapia, haddock], places: [kitchen/fridge, kitchen/freezer]}
  smoked_salmon: {aliases: [lox, smoked_fish, smoked_mackerel], places: [kitchen/fridge]}
  shrimp: {aliases: [prawns, prawn, shrimps, seafood, crab, lobster, mussels, scallops, squid], places: [kitchen/fridge, kitchen/freezer]}
  # ===== produce =====
  apple: {aliases: [apples, green_apple, red_apple, bag_of_apples], places: [kitchen/counter, kitchen/fridge, dining_room/dining_table]}
  banana: {aliases: [bananas, banana_bunch, bunch_of_bananas], places: [kitchen/counter, dining_room/dining_table]}
  orange: {aliases: [oranges, mandarin, clementine, tangerine, satsuma, grapefruit], places: [kitchen/counter, kitchen/fridge, dining_room/dining_table]}
  lemon: {aliases: [lemons, lime, limes, citrus], places: [kitchen/fridge, kitchen/counter]}
  pear: {aliases: [pears, nectarine, peach, plum, apricot, stone_fruit], places: [kitchen/counter, kitchen/fridge]}
  grapes: {aliases: [grape, bunch_of_grapes, red_grapes, green_grapes], places: [kitchen/fridge]}
  berries: {aliases: [strawberries, strawberry, blueberries, blueberry, raspberries, raspberry, blackberries, punnet], places: [kitchen/fridge]}
  cherries: {aliases: [cherry, fresh_cherries], places: [kitchen/fridge]}
  melon: {aliases: [watermelon, cantaloupe, honeydew, melon_slice], places: [kitchen/counter, kitchen/fridge]}
  pineapple: {aliases: [whole_pineapple, mango, mangoes, papaya, kiwi, kiwi_fruit, tropical_fruit], places: [kitchen/counter, kitchen/fridge]}
  avocado: {aliases: [avocados], places: [kitchen/counter, kitchen/fridge]}
  tomato: {aliases: [tomatoes, cherry_tomatoes, vine_tomatoes, plum_tomatoes], places: [kitchen/counter, kitchen/fridge]}
  lettuce: {aliases: [romaine, iceberg_lettuce, salad_leaves, spinach, rocket, arugula, kale, leafy_greens], places: [kitchen/fridge]}
  cucumber: {aliases: [cucumbers, zucchini, courgette, celery, celery_stalks], places: [kitchen/fridge]}
  carrot: {aliases: [carrots, parsnip, beetroot, beet, radish, turnip, root_vegetables], places: [kitchen/fridge, pantry_room/shelf]}
  bell_pepper: {aliases: [pepper_vegetable, capsicum, red_pepper, green_pepper, chilli, chili_pepper, jalapeno], places: [kitchen/fridge]}
  broccoli: {aliases: [cauliflower, cabbage, brussels_sprouts, green_beans, asparagus, peas_in_pod, corn_on_the_cob, eggplant, aubergine], places: [kitchen/fridge]}
  mushroom: {aliases: [mushrooms, button_mushrooms], places: [kitchen/fridge]}
  fresh_herbs: {aliases: [basil, parsley, cilantro, coriander_leaves, mint, fresh_dill, herb_bunch, spring_onion, scallion, leek], places: [kitchen/fridge, kitchen/windowsill]}
  potato: {aliases: [potatoes, bag_of_potatoes, sweet_potato, yam], places: [pantry_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/storage_box]}
  onion: {aliases: [onions, red_onion, shallot, shallots, bag_of_onions], places: [pantry_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  garlic: {aliases: [garlic_bulb, garlic_clove, ginger_root, fresh_ginger], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  squash: {aliases: [butternut_squash, pumpkin, gourd], places: [pantry_room/shelf, kitchen/counter]}
  # ===== bread and bakery =====
  bread: {aliases: [loaf, loaf_of_bread, sliced_bread, bread_loaf, baguette, sourdough, bread_roll, rolls, bun, buns, pita, tortilla, tortillas, naan], places: [kitchen/bread_bin, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  bagel: {aliases: [bagels, english_muffin, croissant, croissants, muffin, muffins, pastry, danish_pastry, doughnut, donut], places: [kitchen/bread_bin, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  crackers: {aliases: [cracker, rice_cakes, crispbread, water_crackers, breadsticks, cracker_box, box_of_crackers], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  # ===== dry goods / pantry =====
  cereal: {aliases: [cereal_box, breakfast_cereal, cornflakes, corn_flakes, granola, muesli, bran_flakes, box_of_cereal], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  oatmeal: {aliases: [oats, rolled_oats, porridge_oats, instant_oatmeal, porridge], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  pasta: {aliases: [spaghetti, penne, macaroni, fusilli, dried_pasta, pasta_box, pasta_bag, lasagne_sheets, linguine, noodles, egg_noodles], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  instant_noodles: {aliases: [ramen, cup_noodles, noodle_cup, pot_noodle, ramen_packet], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  rice: {aliases: [rice_bag, bag_of_rice, basmati_rice, jasmine_rice, brown_rice, risotto_rice, rice_box], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  grains: {aliases: [quinoa, couscous, bulgur, barley, polenta, cornmeal], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  dried_beans: {aliases: [lentils, chickpeas_dried, split_peas, dried_pulses, dry_beans], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  canned_beans: {aliases: [can_of_beans, baked_beans, kidney_beans, black_beans, chickpeas, canned_chickpeas, tin_of_beans], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  canned_tomatoes: {aliases: [tinned_tomatoes, chopped_tomatoes, tomato_paste, tomato_puree, passata, crushed_tomatoes], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  canned_tuna: {aliases: [tuna_can, tin_of_tuna, tinned_tuna, canned_fish, sardines, canned_salmon, anchovies, tuna_fish_can, tuna_fish, tuna_tin], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  canned_meat: {aliases: [potted_meat_can, potted_meat, spam, corned_beef, canned_ham, luncheon_meat_can, canned_chicken], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, pantry_room/kitchen_cabinet]}
  canned_soup: {aliases: [soup_can, tin_of_soup, tinned_soup, canned_chili, tomato_soup_can, soup_tin], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  canned_vegetables: {aliases: [canned_corn, sweetcorn_tin, canned_peas, canned_mushrooms, tinned_vegetables, canned_food, tin_can_food], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  canned_fruit: {aliases: [tinned_fruit, fruit_cup, canned_peaches, canned_pineapple, applesauce], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  coconut_milk: {aliases: [coconut_cream, canned_coconut_milk], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  stock_cubes: {aliases: [bouillon, bouillon_cubes, stock_pot, gravy_granules, gravy_mix, broth_powder], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/spice_rack]}
  peanut_butter: {aliases: [peanut_butter_jar, nut_butter, almond_butter, nutella, chocolate_spread, hazelnut_spread], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  jam: {aliases: [jelly_jar, jam_jar, jelly, preserves, marmalade, fruit_spread], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  honey: {aliases: [honey_jar, honey_bottle, maple_syrup, golden_syrup, agave_syrup, syrup], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  sugar: {aliases: [sugar_bag, granulated_sugar, brown_sugar, caster_sugar, icing_sugar, powdered_sugar, sugar_cubes, sugar_bowl, sweetener, sugar_box, box_of_sugar], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/counter]}
  flour: {aliases: [flour_bag, plain_flour, all_purpose_flour, self_raising_flour, bread_flour, whole_wheat_flour, cornstarch, cornflour], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  baking_powder: {aliases: [baking_soda, bicarbonate_of_soda, bicarb, yeast, dried_yeast, cream_of_tartar], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  baking_chocolate: {aliases: [chocolate_chips, cocoa_powder, cooking_chocolate, sprinkles, food_coloring, vanilla_extract, almond_extract, cake_decorations, fondant, marzipan, icing, royal_icing, frosting, ready_to_roll_icing], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  cake_mix: {aliases: [brownie_mix, pancake_mix, muffin_mix, bread_mix, waffle_mix], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  nuts: {aliases: [almonds, walnuts, cashews, peanuts, pistachios, mixed_nuts, pecans, hazelnuts, trail_mix], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  dried_fruit: {aliases: [raisins, sultanas, dates, dried_apricots, prunes, dried_cranberries, dried_mango], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  seeds: {aliases: [chia_seeds, sunflower_seeds, pumpkin_seeds, flaxseed, sesame_seeds], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  breadcrumbs: {aliases: [panko, croutons, stuffing_mix], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  # ===== snacks and sweets =====
  chips: {aliases: [potato_chips, crisps, bag_of_chips, tortilla_chips, crisp_packet, pringles, corn_chips], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  popcorn: {aliases: [microwave_popcorn, popcorn_kernels, popcorn_bag], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  pretzels: {aliases: [pretzel, pretzel_bag], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  cookies: {aliases: [cookie, biscuits, biscuit, cookie_jar, cookie_box, oreos, digestives, shortbread, wafers], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/counter]}
  granola_bar: {aliases: [cereal_bar, protein_bar, energy_bar, snack_bar, flapjack], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  chocolate: {aliases: [chocolate_bar, candy_bar, box_of_chocolates, chocolates, truffles, dark_chocolate], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  candy: {aliases: [sweets, gummies, gummy_bears, lollipop, lollipops, jelly_beans, mints, chewing_gum, gum, hard_candy, marshmallows, candy_jar], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  # ===== condiments, sauces, oils =====
  ketchup: {aliases: [ketchup_bottle, tomato_ketchup, tomato_sauce_bottle, catsup], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  mustard: {aliases: [mustard_bottle, mustard_jar, dijon_mustard, yellow_mustard, wholegrain_mustard], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  mayonnaise: {aliases: [mayo, mayo_jar, mayonnaise_jar, aioli, salad_cream], places: [kitchen/fridge]}
  salad_dressing: {aliases: [dressing, ranch_dressing, vinaigrette, caesar_dressing, dressing_bottle], places: [kitchen/fridge]}
  barbecue_sauce: {aliases: [bbq_sauce, steak_sauce, brown_sauce, hp_sauce, worcestershire_sauce], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  hot_sauce: {aliases: [chilli_sauce, chili_sauce, sriracha, tabasco, sweet_chili_sauce, hot_sauce_bottle], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/fridge]}
  soy_sauce: {aliases: [soy_sauce_bottle, tamari, fish_sauce, oyster_sauce, teriyaki_sauce, hoisin_sauce], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/fridge, pantry_room/shelf]}
  pasta_sauce: {aliases: [pasta_sauce_jar, marinara, pesto, pesto_jar, tomato_sauce_jar, curry_paste, curry_sauce], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  pickles: {aliases: [pickle_jar, gherkins, olives, olive_jar, capers, relish, sauerkraut, kimchi, chutney], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  olive_oil: {aliases: [olive_oil_bottle, extra_virgin_olive_oil, oil_bottle], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  cooking_oil: {aliases: [vegetable_oil, sunflower_oil, canola_oil, rapeseed_oil, sesame_oil, coconut_oil, cooking_spray, frying_oil], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/counter]}
  vinegar: {aliases: [vinegar_bottle, balsamic_vinegar, apple_cider_vinegar, white_vinegar, rice_vinegar, malt_vinegar, wine_vinegar], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  # ===== spices and seasoning =====
  salt: {aliases: [salt_shaker, table_salt, sea_salt, salt_grinder, salt_cellar, salt_box, kosher_salt], places: [kitchen/spice_rack, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/dining_table]}
  black_pepper: {aliases: [pepper_shaker, pepper_grinder, pepper_mill, peppercorns, ground_pepper, salt_and_pepper], places: [kitchen/spice_rack, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/dining_table]}
  spices: {aliases: [spice_jar, spice, cinnamon, paprika, cumin, turmeric, chili_powder, curry_powder, nutmeg, garam_masala, ground_ginger, cloves, cardamom, spice_bottle], places: [kitchen/spice_rack, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dried_herbs: {aliases: [oregano, dried_basil, thyme, rosemary, bay_leaves, mixed_herbs, italian_seasoning, herb_jar], places: [kitchen/spice_rack, kitchen/kitchen_cabinet, kitchen/cabinet]}
  seasoning_mix: {aliases: [taco_seasoning, seasoning, spice_mix, garlic_powder, onion_powder, msg, seasoning_packet], places: [kitchen/spice_rack, kitchen/kitchen_cabinet, kitchen/cabinet]}
  # ===== drinks =====
  orange_juice: {aliases: [juice, juice_carton, apple_juice, fruit_juice, juice_bottle, cranberry_juice, smoothie, fresh_juice], places: [kitchen/fridge]}
  soda: {aliases: [soda_can, can_of_soda, soft_drink, cola, coke, lemonade, soda_bottle, fizzy_drink, pop, ginger_ale, root_beer], places: [kitchen/fridge, pantry_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  sparkling_water: {aliases: [seltzer, soda_water, club_soda, mineral_water, tonic_water, fizzy_water], places: [kitchen/fridge, pantry_room/shelf]}
  bottled_water: {aliases: [water_bottles_pack, plastic_water_bottle, spring_water, case_of_water], places: [pantry_room/shelf, kitchen/fridge, storage_room/shelf]}
  beer: {aliases: [beer_can, beer_bottle, can_of_beer, lager, ale, cider, six_pack], places: [kitchen/fridge, pantry_room/shelf]}
  wine: {aliases: [wine_bottle, bottle_of_wine, red_wine, white_wine, rose_wine, champagne, prosecco, sparkling_wine], places: ["*/wine_rack", dining_room/bar_cabinet, kitchen/fridge, kitchen/kitchen_cabinet, pantry_room/shelf]}
  spirits: {aliases: [liquor, whiskey, whisky, vodka, gin, rum, tequila, brandy, liqueur, liquor_bottle], places: [dining_room/bar_cabinet, living_room/bar_cabinet, kitchen/kitchen_cabinet, kitchen/cabinet]}
  iced_tea: {aliases: [bottled_tea, cold_brew, iced_coffee, energy_drink, sports_drink, kombucha, protein_shake], places: [kitchen/fridge]}
  coffee_beans: {aliases: [coffee_bag, ground_coffee, coffee, coffee_tin, coffee_jar, bag_of_coffee, master_chef_can, coffee_can, can_of_coffee], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  instant_coffee: {aliases: [instant_coffee_jar, coffee_granules], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  coffee_pods: {aliases: [coffee_capsules, k_cups, nespresso_pods, coffee_pod], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, kitchen/coffee_machine]}
  tea_bags: {aliases: [tea, tea_box, box_of_tea, loose_leaf_tea, green_tea, herbal_tea, black_tea, tea_caddy, tea_tin, chai], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  hot_chocolate: {aliases: [cocoa_mix, drinking_chocolate, malted_drink, hot_cocoa], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  uht_milk: {aliases: [long_life_milk, shelf_stable_milk, powdered_milk, condensed_milk, evaporated_milk], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  # ===== frozen food =====
  ice_cream: {aliases: [ice_cream_tub, gelato, sorbet, frozen_yogurt, ice_lolly, popsicle, ice_pop, ice_cream_bar], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_pizza: {aliases: [pizza_box_frozen, frozen_pizzas], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_vegetables: {aliases: [frozen_peas, frozen_corn, frozen_spinach, frozen_mixed_vegetables, frozen_veg, bag_of_frozen_peas], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_fruit: {aliases: [frozen_berries, frozen_mango, frozen_smoothie_mix], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_meal: {aliases: [tv_dinner, ready_meal, frozen_dinner, frozen_lasagna, microwave_meal, frozen_burrito], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_fish: {aliases: [fish_fingers, fish_sticks, frozen_prawns, frozen_shrimp, frozen_salmon], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_chicken: {aliases: [chicken_nuggets, chicken_tenders, frozen_chicken_breast, frozen_wings], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_potatoes: {aliases: [french_fries, frozen_fries, oven_chips, hash_browns, potato_wedges, tater_tots], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_waffles: {aliases: [frozen_pancakes, frozen_bagels, frozen_bread], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  frozen_dumplings: {aliases: [dumplings, potstickers, gyoza, spring_rolls, samosas, pierogi], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  ice_cubes: {aliases: [ice, ice_tray, ice_cube_tray, bag_of_ice, ice_pack_kitchen], places: [kitchen/freezer, "*/freezer"]}
  ice_pack: {aliases: [cold_pack, gel_pack, freezer_pack, cool_pack], places: [kitchen/freezer, "*/freezer", bathroom/bathroom_cabinet, bathroom/cabinet]}
  # ===== cookware =====
  frying_pan: {aliases: [pan, skillet, fry_pan, non_stick_pan, cast_iron_skillet, omelette_pan, crepe_pan], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove, kitchen/dish_rack]}
  saucepan: {aliases: [sauce_pan, pot, cooking_pot, small_pot, milk_pan], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove, kitchen/dish_rack]}
  stockpot: {aliases: [stock_pot_large, large_pot, soup_pot, pasta_pot], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove]}
  dutch_oven: {aliases: [casserole_dish, casserole_pot, cast_iron_pot, braiser, cocotte], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove, kitchen/oven]}
  wok: {aliases: [stir_fry_pan, wok_pan], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove]}
  grill_pan: {aliases: [griddle, griddle_pan, grill_plate], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove]}
  pressure_cooker: {aliases: [instant_pot, instapot, multicooker, multi_cooker], places: [kitchen/counter, kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  slow_cooker: {aliases: [crock_pot, crockpot], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  steamer: {aliases: [steamer_basket, bamboo_steamer, vegetable_steamer], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  pot_lid: {aliases: [lid, pan_lid, saucepan_lid, glass_lid], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/stove]}
  stovetop_kettle: {aliases: [whistling_kettle, tea_kettle], places: [kitchen/stove, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  # ===== bakeware =====
  baking_sheet: {aliases: [baking_tray, cookie_sheet, sheet_pan, oven_tray, roasting_tray], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/oven]}
  roasting_pan: {aliases: [roasting_tin, roaster], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/oven]}
  baking_dish: {aliases: [oven_dish, gratin_dish, lasagna_dish, pyrex_dish, ovenproof_dish], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/oven]}
  cake_pan: {aliases: [cake_tin, springform_pan, bundt_pan, loaf_pan, loaf_tin, pie_dish, tart_tin, pie_tin], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  muffin_tin: {aliases: [muffin_pan, cupcake_tray, cupcake_pan, bun_tin], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  mixing_bowl: {aliases: [mixing_bowls, large_bowl, prep_bowl, batter_bowl], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/counter]}
  rolling_pin: {aliases: [pastry_roller], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  cooling_rack: {aliases: [wire_rack, cake_rack, baking_rack], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  cookie_cutter: {aliases: [cookie_cutters, pastry_cutter, biscuit_cutter], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  piping_bag: {aliases: [icing_bag, piping_nozzles, pastry_bag, cake_decorating_kit], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  parchment_paper: {aliases: [baking_paper, greaseproof_paper, wax_paper, silicone_baking_mat], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  oven_mitt: {aliases: [oven_glove, oven_gloves, pot_holder, potholder, oven_mitts, trivet, hot_pad], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/counter, kitchen/coat_rack]}
  # ===== kitchen utensils =====
  spatula: {aliases: [turner, fish_slice, flipper, egg_flipper, silicone_spatula], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher]}
  wooden_spoon: {aliases: [cooking_spoon, mixing_spoon, wooden_spatula, stirring_spoon], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  ladle: {aliases: [soup_ladle, serving_ladle], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher]}
  whisk: {aliases: [balloon_whisk, egg_whisk, egg_beater], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher]}
  tongs: {aliases: [kitchen_tongs, salad_tongs, bbq_tongs, serving_tongs], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  slotted_spoon: {aliases: [skimmer, spider_strainer, serving_spoon, pasta_server, pasta_spoon], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher]}
  potato_masher: {aliases: [masher, ricer, potato_ricer], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/utensil_holder]}
  peeler: {aliases: [vegetable_peeler, potato_peeler, julienne_peeler], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/utensil_holder]}
  grater: {aliases: [cheese_grater, box_grater, microplane, zester], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  can_opener: {aliases: [tin_opener, bottle_opener, corkscrew, wine_opener, jar_opener], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  kitchen_scissors: {aliases: [kitchen_shears, poultry_shears, herb_scissors], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/knife_block, kitchen/utensil_holder]}
  chef_knife: {aliases: [kitchen_knife, chefs_knife, bread_knife, paring_knife, carving_knife, santoku, utility_knife_kitchen, cleaver, knife_set], places: [kitchen/knife_block, kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher]}
  knife_sharpener: {aliases: [sharpening_steel, honing_rod, whetstone, sharpening_stone], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/knife_block]}
  cutting_board: {aliases: [chopping_board, chopping_block, bread_board, carving_board, cheese_board, serving_board], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/counter, kitchen/dish_rack]}
  colander: {aliases: [strainer, sieve, pasta_strainer, salad_spinner, sifter, flour_sifter], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/dish_rack]}
  measuring_cup: {aliases: [measuring_cups, measuring_jug, measuring_spoons, measuring_spoon, jug_measure], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  kitchen_scale: {aliases: [food_scale, weighing_scales, digital_kitchen_scale], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  kitchen_timer: {aliases: [egg_timer, cooking_timer], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  meat_thermometer: {aliases: [cooking_thermometer, food_thermometer, candy_thermometer], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  garlic_press: {aliases: [garlic_crusher, citrus_press, lemon_squeezer, juicer_manual, reamer], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  mortar_and_pestle: {aliases: [mortar, pestle, spice_grinder_manual], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  funnel: {aliases: [kitchen_funnel], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  basting_brush: {aliases: [pastry_brush, baster, turkey_baster], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  pizza_cutter: {aliases: [pizza_wheel, pizza_slicer, pizza_stone, pizza_peel], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  ice_cream_scoop: {aliases: [scoop, melon_baller, cookie_scoop], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  skewers: {aliases: [skewer, kebab_skewers, bamboo_skewers, toothpicks, cocktail_sticks], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  chopsticks: {aliases: [chopstick, chopstick_set, chopstick_rest], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/utensil_holder, kitchen/dishwasher]}
  # ===== cutlery =====
  fork: {aliases: [forks, dinner_fork, salad_fork, dessert_fork, cake_fork], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher, dining_room/sideboard]}
  table_knife: {aliases: [knife, knives, dinner_knife, butter_knife, steak_knife, cheese_knife], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher, dining_room/sideboard]}
  spoon: {aliases: [spoons, tablespoon, teaspoon, soup_spoon, dessert_spoon], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/dishwasher, dining_room/sideboard]}
  cutlery_set: {aliases: [cutlery, silverware, flatware, cutlery_tray, cutlery_organizer, cutlery_basket], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, dining_room/sideboard, kitchen/dishwasher]}
  serving_utensils: {aliases: [serving_fork, cake_server, cake_slice_server, salad_servers, carving_fork, gravy_ladle], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, dining_room/sideboard]}
  # ===== dishes and glassware =====
  plate: {aliases: [plates, dinner_plate, side_plate, dessert_plate, dish, salad_plate, plastic_plate], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher, dining_room/sideboard, kitchen/dish_rack]}
  bowl: {aliases: [bowls, cereal_bowl, soup_bowl, pasta_bowl, rice_bowl, dessert_bowl, ramekin], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher, kitchen/dish_rack]}
  serving_bowl: {aliases: [salad_bowl_serving, serving_dish, serving_platter, platter, fruit_bowl, tureen, gravy_boat], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, dining_room/dining_table]}
  mug: {aliases: [mugs, coffee_mug, tea_mug, travel_mug, cup, coffee_cup, teacup, espresso_cup], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher, kitchen/dish_rack, kitchen/coffee_machine]}
  saucer: {aliases: [saucers, tea_saucer], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher, dining_room/sideboard]}
  drinking_glass: {aliases: [glass, glasses_drinking, tumbler, water_glass, highball, juice_glass, pint_glass, drinking_glasses], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher, kitchen/dish_rack]}
  wine_glass: {aliases: [wine_glasses, champagne_flute, champagne_glass, goblet, stemware], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, dining_room/bar_cabinet]}
  cocktail_glass: {aliases: [martini_glass, whiskey_glass, shot_glass, rocks_glass, brandy_glass, cocktail_shaker, jigger], places: [dining_room/bar_cabinet, living_room/bar_cabinet, kitchen/kitchen_cabinet, kitchen/cabinet]}
  pitcher: {aliases: [jug, water_jug, water_pitcher, carafe, decanter, milk_jug_serving, creamer_jug], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, kitchen/fridge]}
  teapot: {aliases: [tea_pot, tea_set, coffee_pot, cafetiere, french_press, moka_pot, pour_over], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  sippy_cup: {aliases: [kids_cup, toddler_cup, beaker, plastic_cup, kids_plate, kids_bowl], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher]}
  egg_cup: {aliases: [egg_cups, butter_dish_ceramic, sugar_pot, condiment_dish, dipping_bowl], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard]}
  tray: {aliases: [serving_tray, tea_tray, breakfast_tray, lap_tray], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, kitchen/counter]}
  placemat: {aliases: [placemats, place_mat, table_mat, coaster, coasters, table_runner], places: [dining_room/sideboard, dining_room/dining_table, kitchen/kitchen_cabinet, kitchen/cabinet, living_room/coffee_table]}
  tablecloth: {aliases: [table_cloth, table_linen, cloth_napkin, cloth_napkins, napkin_ring, napkin_rings], places: [dining_room/sideboard, kitchen/kitchen_cabinet, "*/linen_cabinet", kitchen/cabinet, laundry_room/laundry_basket]}
  napkin_holder: {aliases: [serviette_holder, napkin_dispenser], places: [dining_room/dining_table, kitchen/kitchen_table, kitchen/counter]}
  cake_stand: {aliases: [cake_plate, tiered_stand, cake_dome], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard]}
  # ===== small kitchen appliances =====
  toaster: {aliases: [pop_up_toaster, bread_toaster, toaster_oven, mini_oven, sandwich_toaster, panini_press], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  electric_kettle: {aliases: [kettle, water_kettle, electric_jug], places: [kitchen/counter]}
  blender: {aliases: [smoothie_maker, nutribullet, blender_jug, stick_blender, immersion_blender, hand_blender], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  food_processor: {aliases: [chopper, mini_chopper, food_chopper, spiralizer], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/counter]}
  stand_mixer: {aliases: [mixer, kitchen_mixer, hand_mixer, electric_whisk, kitchenaid], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  juicer: {aliases: [electric_juicer, juice_extractor, citrus_juicer], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/counter]}
  rice_cooker: {aliases: [rice_steamer, electric_rice_cooker], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  air_fryer: {aliases: [airfryer, deep_fryer, fryer], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  waffle_maker: {aliases: [waffle_iron, pancake_maker, crepe_maker, sandwich_maker], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, pantry_room/shelf]}
  coffee_grinder: {aliases: [grinder, spice_grinder, burr_grinder, milk_frother, frother], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  bread_maker: {aliases: [bread_machine, breadmaker], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  ice_cream_maker: {aliases: [yogurt_maker, soda_maker, sodastream, popcorn_maker, dehydrator, food_dehydrator], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, pantry_room/shelf, storage_room/shelf]}
  water_filter_jug: {aliases: [brita, filter_jug, water_filter_pitcher, filter_cartridge], places: [kitchen/fridge, kitchen/counter]}
  # ===== food storage =====
  food_container: {aliases: [tupperware, plastic_container, storage_container, lunch_box, lunchbox, bento_box, glass_container, takeout_container, food_storage_container], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher]}
  storage_jar: {aliases: [jar, mason_jar, glass_jar, kilner_jar, canister, flour_canister, sugar_canister, airtight_container], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  aluminum_foil: {aliases: [aluminium_foil, tin_foil, foil, foil_roll], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  plastic_wrap: {aliases: [cling_film, cling_wrap, saran_wrap, food_wrap, beeswax_wrap], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  zip_bags: {aliases: [ziploc_bags, ziplock_bag, sandwich_bags, freezer_bags, food_bags, reusable_bags_food], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  bag_clip: {aliases: [chip_clip, food_clip, bag_clips, twist_ties], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  water_bottle: {aliases: [reusable_water_bottle, drink_bottle, sports_bottle, flask, thermos, vacuum_flask, hydro_flask], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, kitchen/dish_rack]}
  paper_towels: {aliases: [paper_towel, paper_towel_roll, kitchen_roll, kitchen_paper, paper_towel_holder], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  paper_napkins: {aliases: [napkins, napkin, serviettes, serviette, paper_serviettes], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, kitchen/counter]}
  paper_plates: {aliases: [disposable_plates, paper_cups, plastic_cutlery, disposable_cups, plastic_forks, party_plates, straws, drinking_straws], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, storage_room/shelf]}
  trash_bags: {aliases: [bin_bags, garbage_bags, bin_liners, rubbish_bags, trash_bag_roll, bin_liner, garbage_bag, trash_bag, bin_bag, rubbish_bag], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, "*/cleaning_cabinet", utility_room/shelf, pantry_room/shelf]}
  shopping_bag: {aliases: [tote_bag, reusable_bag, grocery_bag, carrier_bag, bag_for_life, string_bag], places: [kitchen/kitchen_cabinet, kitchen/cabinet, corridor/coat_rack, pantry_room/shelf, utility_room/shelf]}
  # ===== kitchen cleaning =====
  dish_soap: {aliases: [dishwashing_liquid, washing_up_liquid, dish_detergent, dish_liquid, fairy_liquid], places: [kitchen/sink, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dishwasher_tablets: {aliases: [dishwasher_detergent, dishwasher_pods, dishwasher_powder, rinse_aid, dishwasher_salt], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, utility_room/shelf]}
  sponge: {aliases: [kitchen_sponge, scrubber, scouring_pad, scrub_sponge, steel_wool, brillo_pad, dish_sponge, sponges, washing_up_sponge], places: [kitchen/sink, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dish_brush: {aliases: [washing_up_brush, bottle_brush, pot_brush, scrub_brush], places: [kitchen/sink, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dish_towel: {aliases: [tea_towel, dishcloth, dish_cloth, kitchen_towel, dish_rag, drying_towel], places: [kitchen/counter, kitchen/kitchen_cabinet:drawer, kitchen/cabinet, kitchen/towel_rack, laundry_room/laundry_basket]}
  sink_strainer: {aliases: [drying_mat, dish_drying_mat, sink_mat, plug_strainer], places: [kitchen/sink, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  surface_spray: {aliases: [all_purpose_cleaner, multi_surface_cleaner, kitchen_cleaner, antibacterial_spray, degreaser, countertop_spray, cleaning_spray, spray_bottle], places: [kitchen/kitchen_cabinet:lower, "*/cleaning_cabinet", kitchen/cabinet, utility_room/shelf, storage_room/shelf]}
  oven_cleaner: {aliases: [hob_cleaner, stainless_steel_cleaner, descaler, limescale_remover], places: [kitchen/kitchen_cabinet:lower, "*/cleaning_cabinet", kitchen/cabinet, utility_room/shelf]}
  disinfectant_wipes: {aliases: [cleaning_wipes, antibacterial_wipes, clorox_wipes, disinfecting_wipes, surface_wipes], places: [kitchen/kitchen_cabinet:lower, "*/cleaning_cabinet", kitchen/cabinet, utility_room/shelf, bathroom/bathroom_cabinet]}
  rubber_gloves: {aliases: [cleaning_gloves, washing_up_gloves, dish_gloves, marigolds], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, kitchen/sink, "*/cleaning_cabinet", utility_room/shelf]}
  microfiber_cloth: {aliases: [cleaning_cloth, microfibre_cloth, dust_cloth, duster_cloth, rag, rags, cleaning_rag, chamois, cloth, cloths, cleaning_cloths, wiping_cloth], places: ["*/cleaning_cabinet", utility_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, storage_room/shelf]}
  # ===== bathroom cleaning =====
  toilet_brush: {aliases: [toilet_brush_holder, toilet_plunger, plunger, loo_brush], places: [bathroom/toilet, bathroom/bathroom_cabinet, bathroom/cabinet]}
  toilet_cleaner: {aliases: [bleach, toilet_bowl_cleaner, toilet_duck, toilet_gel], places: [bathroom/bathroom_cabinet, bathroom/cabinet, "*/cleaning_cabinet", utility_room/shelf]}
  bathroom_cleaner: {aliases: [shower_cleaner, tile_cleaner, mould_remover, mold_spray, bathroom_spray, glass_cleaner, window_cleaner, windex, mirror_cleaner], places: [bathroom/bathroom_cabinet, "*/cleaning_cabinet", bathroom/cabinet, utility_room/shelf, storage_room/shelf]}
  squeegee: {aliases: [shower_squeegee, window_squeegee], places: [bathroom/bathtub, "*/cleaning_cabinet", utility_room/shelf]}
  air_freshener: {aliases: [room_spray, air_freshener_spray, reed_diffuser, plug_in_freshener, odour_eliminator, febreze], places: [bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet, utility_room/shelf, living_room/shelf]}
  # ===== floor cleaning =====
  vacuum_cleaner: {aliases: [vacuum, hoover, stick_vacuum, cordless_vacuum, upright_vacuum, handheld_vacuum, dustbuster, vacuum_attachments], places: ["*/cleaning_cabinet", utility_room/cabinet, storage_room/cabinet, corridor/wardrobe, storage_room/shelf]}
  robot_vacuum: {aliases: [roomba, robotic_vacuum, robot_hoover, robot_mop], places: [living_room/carpet, corridor/carpet, "*/carpet"]}
  mop: {aliases: [mop_bucket, floor_mop, spin_mop, steam_mop, swiffer, mop_head], places: ["*/cleaning_cabinet", utility_room/cabinet, storage_room/cabinet, laundry_room/cabinet, garage/garage_shelf]}
  broom: {aliases: [sweeping_brush, push_broom, dustpan, dust_pan, dustpan_and_brush, hand_brush], places: ["*/cleaning_cabinet", utility_room/cabinet, storage_room/cabinet, kitchen/kitchen_cabinet, garage/garage_shelf]}
  bucket: {aliases: [cleaning_bucket, pail, plastic_bucket], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf, garage/garage_shelf, laundry_room/shelf]}
  floor_cleaner: {aliases: [floor_polish, wood_floor_cleaner, carpet_cleaner, carpet_shampoo, stain_remover_carpet], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  duster: {aliases: [feather_duster, lint_roller, dusting_wand, lint_brush], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf, closet/shelf]}
  furniture_polish: {aliases: [wood_polish, pledge, leather_cleaner, silver_polish, metal_polish], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  cleaning_caddy: {aliases: [cleaning_supplies, cleaning_kit, cleaning_bucket_caddy], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  # ===== laundry supplies =====
  laundry_detergent: {aliases: [washing_powder, washing_liquid, laundry_pods, laundry_liquid, detergent, laundry_soap, tide_pods, washing_capsules], places: [laundry_room/shelf, laundry_room/washer, utility_room/shelf, laundry_room/cabinet]}
  fabric_softener: {aliases: [fabric_conditioner, softener, dryer_sheets, laundry_scent_beads, dryer_balls], places: [laundry_room/shelf, utility_room/shelf, laundry_room/cabinet]}
  stain_remover: {aliases: [vanish, oxiclean, laundry_stain_remover, pre_wash_spray, spot_remover, laundry_bleach], places: [laundry_room/shelf, utility_room/shelf, laundry_room/cabinet]}
  clothes_pegs: {aliases: [clothespins, clothes_pins, pegs, peg_bag, clothes_line_pegs], places: [laundry_room/shelf, utility_room/shelf, laundry_room/laundry_basket]}
  clothes_hanger: {aliases: [hanger, hangers, coat_hanger, trouser_hanger, suit_hanger, wooden_hanger], places: [bedroom/wardrobe, closet/wardrobe, laundry_room/shelf]}
  iron: {aliases: [clothes_iron, steam_iron, steamer_clothes, garment_steamer, travel_iron], places: [laundry_room/shelf, laundry_room/ironing_board, utility_room/shelf, laundry_room/cabinet]}
  ironing_board_cover: {aliases: [ironing_mat, starch_spray, ironing_spray, ironing_water], places: [laundry_room/shelf, utility_room/shelf, laundry_room/cabinet]}
  mesh_laundry_bag: {aliases: [delicates_bag, washing_bag, lingerie_bag], places: [laundry_room/shelf, laundry_room/laundry_basket]}
  lint_remover: {aliases: [lint_trap, fabric_shaver, bobble_remover, de_piller], places: [laundry_room/shelf, bedroom/dresser, utility_room/shelf]}
  # ===== toiletries: oral care =====
  toothbrush: {aliases: [electric_toothbrush, toothbrush_holder, toothbrush_head, toothbrush_cup, manual_toothbrush, kids_toothbrush], places: [bathroom/sink, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  toothpaste: {aliases: [toothpaste_tube, tube_of_toothpaste, kids_toothpaste], places: [bathroom/sink, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  mouthwash: {aliases: [mouth_rinse, listerine, mouthwash_bottle], places: [bathroom/sink, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  dental_floss: {aliases: [floss, floss_picks, interdental_brushes, water_flosser, waterpik, tongue_scraper], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/sink, bathroom/shelf]}
  denture_case: {aliases: [retainer_case, mouth_guard, night_guard, denture_cleaner, retainer], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/sink, bedroom/nightstand]}
  # ===== toiletries: bathing and hair =====
  hand_soap: {aliases: [soap, bar_of_soap, liquid_soap, soap_dispenser, hand_wash, soap_dish, soap_bar, hand_sanitizer_pump, soap_bottle, hand_soap_bottle, liquid_soap_bottle, soap_pump], places: [bathroom/sink, kitchen/sink, bathroom/bathroom_cabinet, bathroom/cabinet]}
  body_wash: {aliases: [shower_gel, bath_soap, body_soap, shower_cream], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet]}
  shampoo: {aliases: [shampoo_bottle, dry_shampoo, anti_dandruff_shampoo, kids_shampoo, shampoo_bar], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet]}
  conditioner: {aliases: [hair_conditioner, conditioner_bottle, hair_mask, leave_in_conditioner, hair_treatment], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet]}
  bath_products: {aliases: [bubble_bath, bath_bomb, bath_salts, bath_oil, bath_foam, epsom_salts], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet]}
  loofah: {aliases: [bath_sponge, shower_puff, body_scrubber, back_scrubber, exfoliating_glove, wash_mitt, natural_sponge], places: [bathroom/bathtub, bathroom/towel_rack, bathroom/shelf]}
  razor: {aliases: [safety_razor, disposable_razor, razor_blades, shaving_razor, electric_shaver, shaver, trimmer, beard_trimmer], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/sink, bathroom/shelf]}
  shaving_cream: {aliases: [shaving_foam, shaving_gel, aftershave, shaving_brush, beard_oil, pre_shave_oil], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bathroom/sink]}
  deodorant: {aliases: [antiperspirant, roll_on, deodorant_spray, deodorant_stick, body_spray], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser]}
  hairbrush: {aliases: [hair_brush, comb, wide_tooth_comb, paddle_brush, detangling_brush, round_brush], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser, bathroom/shelf, bathroom/sink]}
  hairdryer: {aliases: [hair_dryer, blow_dryer, hairdrier, blowdryer, diffuser_attachment], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser, bathroom/shelf, bedroom/wardrobe]}
  hair_straightener: {aliases: [flat_iron, straighteners, curling_iron, curling_wand, hot_brush, hair_curler, heated_rollers], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/wardrobe, bathroom/shelf]}
  hair_products: {aliases: [hair_gel, hairspray, hair_spray, mousse_hair, hair_wax, pomade, hair_serum, hair_oil, heat_protectant], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser]}
  hair_accessories: {aliases: [hair_ties, hair_tie, scrunchie, scrunchies, hair_clips, bobby_pins, hair_band, headband, hair_elastics, claw_clip], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/jewelry_box, bathroom/shelf]}
  shower_cap: {aliases: [hair_towel, hair_turban, hair_wrap], places: [bathroom/towel_rack, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  # ===== toiletries: skin, nails, hygiene =====
  moisturizer: {aliases: [moisturiser, face_cream, night_cream, body_lotion, lotion, hand_cream, body_butter, skin_cream], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser, bedroom/nightstand]}
  face_wash: {aliases: [facial_cleanser, cleanser, micellar_water, facial_toner, face_scrub, exfoliator, cleansing_balm], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/sink, bathroom/shelf]}
  serum: {aliases: [face_serum, eye_cream, face_oil, retinol, vitamin_c_serum, face_mask, sheet_mask, skincare], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser]}
  sunscreen: {aliases: [sun_cream, sunblock, suntan_lotion, after_sun, spf_lotion, sun_spray], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, corridor/console_table]}
  lip_balm: {aliases: [chapstick, lip_salve, vaseline, petroleum_jelly, lip_care], places: [bedroom/nightstand, bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser]}
  cotton_pads: {aliases: [cotton_balls, cotton_wool, cotton_buds, cotton_swabs, q_tips, makeup_remover_pads], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser]}
  nail_clippers: {aliases: [nail_clipper, nail_scissors, nail_file, emery_board, tweezers, cuticle_pusher, manicure_set, pedicure_set, foot_file], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser, bathroom/shelf]}
  nail_polish: {aliases: [nail_varnish, nail_polish_remover, top_coat, base_coat, acetone, nail_kit], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  feminine_hygiene: {aliases: [tampons, sanitary_pads, sanitary_towels, pads, panty_liners, menstrual_cup, period_pants], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  toilet_paper: {aliases: [toilet_roll, loo_roll, toilet_tissue, bathroom_tissue, toilet_paper_roll, tp, toilet_paper_pack], places: [bathroom/toilet, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, storage_room/shelf]}
  tissues: {aliases: [tissue_box, box_of_tissues, facial_tissues, kleenex, pocket_tissues, tissue_pack], places: [bedroom/nightstand, living_room/side_table, bathroom/shelf, living_room/coffee_table, home_office/desk]}
  wet_wipes: {aliases: [baby_wipes, flushable_wipes, makeup_wipes, face_wipes], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, childs_room/changing_table]}
  contact_lenses: {aliases: [contact_lens_case, lens_solution, contact_lens_solution, contacts], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/sink, bedroom/nightstand]}
  perfume: {aliases: [fragrance, cologne, eau_de_toilette, perfume_bottle, body_mist, scent], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  bathroom_scale: {aliases: [weighing_scale, scales, body_scale, smart_scale], places: [bathroom/carpet, bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/carpet]}
  hand_mirror: {aliases: [compact_mirror, makeup_mirror, magnifying_mirror, vanity_mirror_small], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  # ===== cosmetics =====
  lipstick: {aliases: [lip_gloss, lip_liner, lip_tint, lip_stain, liquid_lipstick], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/jewelry_box]}
  foundation: {aliases: [concealer, primer, bb_cream, tinted_moisturiser, setting_spray, face_powder, pressed_powder, loose_powder], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  mascara: {aliases: [eyeliner, eye_pencil, eyebrow_pencil, brow_gel, false_eyelashes, eyelash_curler], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  eyeshadow: {aliases: [eyeshadow_palette, makeup_palette, blush, blusher, bronzer, highlighter_makeup, contour_palette], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  makeup_brush: {aliases: [makeup_brushes, brush_set, beauty_blender, makeup_sponge, powder_puff, brush_holder], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf]}
  makeup_bag: {aliases: [cosmetics_bag, makeup_case, vanity_case, toiletry_bag, wash_bag, dopp_kit, sponge_bag, makeup_organizer], places: [bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/wardrobe]}
  makeup_remover: {aliases: [eye_makeup_remover, cleansing_oil, makeup_remover_cloth], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bathroom/shelf, bedroom/dresser]}
  # ===== medicine and first aid =====
  pain_reliever: {aliases: [painkillers, ibuprofen, paracetamol, acetaminophen, aspirin, tylenol, advil, pain_relief_tablets], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet, bedroom/nightstand]}
  prescription_medicine: {aliases: [medication, medicine, pill_bottle, pills, tablets, prescription_bottle, medicine_bottle, pill_organizer, pill_box], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet, bedroom/nightstand]}
  cold_medicine: {aliases: [cough_syrup, cough_medicine, throat_lozenges, cough_drops, decongestant, nasal_spray, flu_tablets, allergy_medicine, antihistamine], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet, bedroom/nightstand]}
  vitamins: {aliases: [vitamin_bottle, multivitamin, supplements, fish_oil, vitamin_d, probiotics, gummy_vitamins], places: [kitchen/kitchen_cabinet, kitchen/cabinet, bathroom/bathroom_cabinet, kitchen/counter]}
  digestive_medicine: {aliases: [antacid, rennie, tums, laxative, anti_diarrhea, rehydration_sachets, indigestion_tablets], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  first_aid_kit: {aliases: [first_aid_box, medical_kit, first_aid_bag, emergency_kit_medical], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet, utility_room/shelf, garage/garage_shelf]}
  bandages: {aliases: [band_aid, band_aids, plasters, sticking_plasters, adhesive_bandage, gauze, gauze_pads, medical_tape, bandage_roll, elastic_bandage, blister_plasters], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  antiseptic: {aliases: [antiseptic_cream, antiseptic_wipes, rubbing_alcohol, hydrogen_peroxide, iodine, savlon, dettol, antibiotic_ointment, neosporin], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  thermometer: {aliases: [medical_thermometer, digital_thermometer, ear_thermometer, forehead_thermometer, fever_thermometer], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/nightstand, kitchen/kitchen_cabinet]}
  blood_pressure_monitor: {aliases: [bp_monitor, pulse_oximeter, glucose_meter, blood_glucose_monitor, nebulizer], places: [bedroom/nightstand, bathroom/bathroom_cabinet, bathroom/cabinet, home_office/shelf]}
  inhaler: {aliases: [asthma_inhaler, spacer, epipen, epinephrine_pen], places: [bedroom/nightstand, bathroom/bathroom_cabinet, bathroom/cabinet, corridor/console_table]}
  eye_drops: {aliases: [ear_drops, eye_wash, saline_solution, ear_plugs_medical], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/nightstand]}
  hot_water_bottle: {aliases: [heating_pad, heat_pack, wheat_bag, electric_heat_pad], places: [bedroom/bed, bedroom/wardrobe, bedroom/nightstand, bathroom/bathroom_cabinet, bathroom/cabinet]}
  face_mask_medical: {aliases: [surgical_mask, face_masks, n95_mask, disposable_mask, ffp2_mask], places: [corridor/console_table, bathroom/bathroom_cabinet, bathroom/cabinet, lobby/console_table]}
  hand_sanitizer: {aliases: [hand_gel, sanitizer, alcohol_gel, hand_sanitiser], places: [corridor/console_table, bathroom/sink, kitchen/counter, lobby/console_table]}
  condoms: {aliases: [condom, lubricant, contraceptives, pregnancy_test], places: [bedroom/nightstand, bathroom/bathroom_cabinet, bathroom/cabinet]}
  walking_aid: {aliases: [walking_stick, cane, crutches, crutch, walker_frame, zimmer_frame], places: [corridor/coat_rack, corridor/umbrella_stand, bedroom/nightstand, lobby/coat_rack]}
  # ===== towels and bath linens =====
  bath_towel: {aliases: [towel, towels, large_towel, shower_towel, bath_sheet, beach_towel_bath], places: [bathroom/towel_rack, "*/linen_cabinet", bathroom/bathroom_cabinet, bathroom/shelf, laundry_room/laundry_basket]}
  hand_towel: {aliases: [hand_towels, guest_towel, face_cloth, facecloth, washcloth, flannel_cloth, wash_cloth], places: [bathroom/towel_rack, "*/linen_cabinet", bathroom/bathroom_cabinet, bathroom/shelf, laundry_room/laundry_basket]}
  bath_mat: {aliases: [bathmat, shower_mat, bath_rug, non_slip_bath_mat], places: [bathroom/carpet, bathroom/bathtub, bathroom/towel_rack]}
  bathrobe: {aliases: [robe, dressing_gown, bath_robe, housecoat, kimono_robe], places: [bathroom/towel_rack, bedroom/wardrobe, bathroom/coat_rack, bedroom/coat_rack, laundry_room/laundry_basket]}
  beach_towel: {aliases: [pool_towel, swim_towel, microfibre_towel, gym_towel, sports_towel], places: ["*/linen_cabinet", bathroom/bathroom_cabinet, closet/shelf, storage_room/shelf, laundry_room/laundry_basket]}
  shower_curtain: {aliases: [shower_liner, shower_curtain_rings], places: [bathroom/bathtub, bathroom/bathroom_cabinet, bathroom/cabinet]}
  # ===== bedding =====
  pillow: {aliases: [bed_pillow, pillows, memory_foam_pillow, body_pillow, neck_pillow, travel_pillow, pregnancy_pillow], places: [bedroom/bed, "*/linen_cabinet", bedroom/wardrobe, closet/shelf]}
  pillowcase: {aliases: [pillow_case, pillowcases, pillow_slip, pillow_sham, pillow_protector], places: [bedroom/bed, "*/linen_cabinet", bedroom/wardrobe, bedroom/dresser, laundry_room/laundry_basket]}
  bed_sheet: {aliases: [sheet, sheets, bedsheet, fitted_sheet, flat_sheet, sheet_set, bed_linen, bedding, mattress_protector, mattress_topper], places: [bedroom/bed, "*/linen_cabinet", bedroom/wardrobe, bathroom/bathroom_cabinet, laundry_room/laundry_basket]}
  duvet: {aliases: [comforter, quilt, duvet_cover, doona, eiderdown, bedspread, coverlet, duvet_insert], places: [bedroom/bed, "*/linen_cabinet", bedroom/wardrobe, storage_room/storage_box, closet/shelf]}
  blanket: {aliases: [fleece_blanket, wool_blanket, electric_blanket, weighted_blanket, bed_blanket, spare_blanket], places: [bedroom/bed, "*/linen_cabinet", bedroom/wardrobe, bedroom/storage_box, closet/shelf]}
  throw_blanket: {aliases: [throw, sofa_throw, couch_blanket, knitted_throw, afghan, lap_blanket], places: [living_room/sofa, living_room/armchair, bedroom/bed, living_room/storage_box, television_room/sofa]}
  cushion: {aliases: [throw_pillow, sofa_cushion, decorative_pillow, scatter_cushion, cushions, accent_pillow, bolster], places: [living_room/sofa, living_room/armchair, bedroom/bed, television_room/sofa]}
  sleeping_bag: {aliases: [camping_mat, sleeping_mat, inflatable_mattress, air_mattress, air_bed], places: [storage_room/shelf, garage/garage_shelf, closet/shelf, storage_room/storage_box, laundry_room/laundry_basket]}
  baby_blanket: {aliases: [swaddle, swaddle_blanket, receiving_blanket, muslin_cloth, muslin, cot_sheet, crib_sheet, sleep_sack, baby_sleeping_bag], places: [childs_room/bed, childs_room/dresser, childs_room/changing_table, childs_room/wardrobe, laundry_room/laundry_basket]}
  eye_mask: {aliases: [sleep_mask, sleeping_mask, earplugs, ear_plugs, sleep_aid], places: [bedroom/nightstand, bedroom/bed]}
  # ===== clothing =====
  t_shirt: {aliases: [tshirt, tee, tee_shirt, t_shirts, tank_top, vest_top, camisole, crop_top, polo_shirt], places: [bedroom/dresser, bedroom/wardrobe, closet/wardrobe, laundry_room/laundry_basket]}
  shirt: {aliases: [dress_shirt, button_down_shirt, blouse, flannel_shirt, work_shirt, shirts], places: [bedroom/wardrobe, closet/wardrobe, bedroom/dresser, laundry_room/laundry_basket]}
  sweater: {aliases: [jumper, pullover, sweatshirt, cardigan, knitwear, hoodie, hooded_sweatshirt, fleece, sweaters], places: [bedroom/dresser, bedroom/wardrobe, closet/shelf, laundry_room/laundry_basket]}
  trousers: {aliases: [pants, slacks, chinos, dress_pants, cargo_pants, trouser, khakis], places: [bedroom/wardrobe, bedroom/dresser, closet/wardrobe, laundry_room/laundry_basket]}
  jeans: {aliases: [denim_jeans, denims, jean, jeggings], places: [bedroom/dresser, bedroom/wardrobe, closet/shelf, laundry_room/laundry_basket]}
  shorts: {aliases: [short_pants, denim_shorts, cycling_shorts, bermuda_shorts], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  skirt: {aliases: [skirts, mini_skirt, maxi_skirt, pleated_skirt], places: [bedroom/wardrobe, bedroom/dresser, closet/wardrobe, laundry_room/laundry_basket]}
  dress: {aliases: [dresses, sundress, evening_dress, gown, ball_gown, cocktail_dress, summer_dress, jumpsuit, romper], places: [bedroom/wardrobe, closet/wardrobe, laundry_room/laundry_basket]}
  suit: {aliases: [suit_jacket, blazer, sport_coat, tuxedo, waistcoat, dinner_jacket, suit_trousers], places: [bedroom/wardrobe, closet/wardrobe]}
  jacket: {aliases: [light_jacket, denim_jacket, leather_jacket, bomber_jacket, windbreaker, rain_jacket, raincoat, anorak, cagoule, softshell], places: [corridor/coat_rack, lobby/coat_rack, bedroom/wardrobe, closet/wardrobe]}
  coat: {aliases: [overcoat, winter_coat, parka, puffer_jacket, down_jacket, trench_coat, peacoat, duffle_coat, wool_coat], places: [corridor/coat_rack, lobby/coat_rack, closet/wardrobe, corridor/wardrobe, bedroom/wardrobe]}
  underwear: {aliases: [boxers, briefs, boxer_shorts, panties, knickers, underpants, lingerie, bra, bras, sports_bra, thong, undershirt], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  socks: {aliases: [sock, pair_of_socks, ankle_socks, tights, stockings, pantyhose, leggings, hosiery], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  pajamas: {aliases: [pyjamas, pjs, nightgown, nightie, nightdress, sleepwear, loungewear, onesie, night_shirt], places: [bedroom/bed, bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  sportswear: {aliases: [gym_clothes, workout_clothes, activewear, tracksuit, track_pants, sweatpants, joggers, running_shorts, sports_top, jersey, football_shirt], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket, exercise_room/shelf]}
  swimwear: {aliases: [swimsuit, bathing_suit, swimming_costume, bikini, swim_trunks, swimming_trunks, board_shorts, rash_guard, wetsuit], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  dirty_clothes: {aliases: [dirty_laundry, worn_clothes, used_clothes, laundry, pile_of_clothes, sweaty_clothes], places: [laundry_room/laundry_basket, bedroom/laundry_basket, bathroom/laundry_basket, laundry_room/washer]}
  clean_laundry: {aliases: [folded_clothes, folded_laundry, clean_clothes, washed_clothes], places: [bedroom/dresser, bedroom/wardrobe, closet/shelf, bedroom/bed]}
  work_uniform: {aliases: [uniform, school_uniform, scrubs, overalls, coveralls, chef_whites, work_clothes], places: [bedroom/wardrobe, closet/wardrobe, laundry_room/laundry_basket]}
  apron: {aliases: [kitchen_apron, cooking_apron, bbq_apron, pinafore], places: [kitchen/coat_rack, kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/towel_rack, laundry_room/laundry_basket]}
  # ===== winter wear and headwear =====
  scarf: {aliases: [scarves, wool_scarf, shawl, pashmina, snood, neck_warmer, wrap_shawl], places: [corridor/coat_rack, bedroom/wardrobe, bedroom/dresser, closet/shelf, laundry_room/laundry_basket]}
  gloves: {aliases: [glove, mittens, mitten, winter_gloves, leather_gloves, knitted_gloves], places: [corridor/console_table, corridor/coat_rack, bedroom/dresser, closet/shelf]}
  winter_hat: {aliases: [beanie, woolly_hat, bobble_hat, knit_hat, toque, earmuffs, balaclava], places: [corridor/coat_rack, closet/shelf, bedroom/dresser, corridor/console_table]}
  hat: {aliases: [sun_hat, fedora, panama_hat, bucket_hat, straw_hat, cowboy_hat, trilby, hats], places: [corridor/coat_rack, closet/shelf, bedroom/wardrobe, lobby/coat_rack]}
  baseball_cap: {aliases: [cap, snapback, peaked_cap, visor], places: [corridor/coat_rack, closet/shelf, bedroom/wardrobe, bedroom/dresser]}
  # ===== shoes =====
  sneakers: {aliases: [trainers, running_shoes, sneaker, trainer, athletic_shoes, gym_shoes, tennis_shoes, canvas_shoes, plimsolls], places: [corridor/shoe_rack, lobby/shoe_rack, bedroom/wardrobe, closet/shoe_rack]}
  dress_shoes: {aliases: [shoes, shoe, leather_shoes, oxfords, brogues, loafers, pumps, flats, ballet_flats, court_shoes, pair_of_shoes], places: [corridor/shoe_rack, closet/shoe_rack, bedroom/wardrobe, lobby/shoe_rack]}
  high_heels: {aliases: [heels, stilettos, wedges, platform_shoes, kitten_heels], places: [closet/shoe_rack, bedroom/wardrobe, corridor/shoe_rack]}
  boots: {aliases: [boot, ankle_boots, chelsea_boots, winter_boots, snow_boots, knee_high_boots, hiking_boots, walking_boots, work_boots], places: [corridor/shoe_rack, lobby/shoe_rack, closet/shoe_rack, garage/shoe_rack]}
  rain_boots: {aliases: [wellies, wellington_boots, wellingtons, gumboots, rubber_boots], places: [corridor/shoe_rack, garage/shoe_rack, lobby/shoe_rack, utility_room/shoe_rack]}
  sandals: {aliases: [sandal, flip_flops, flipflops, thongs_footwear, sliders, slides, crocs, espadrilles], places: [corridor/shoe_rack, closet/shoe_rack, bedroom/wardrobe]}
  slippers: {aliases: [slipper, house_shoes, moccasins, bedroom_slippers, fluffy_slippers], places: [bedroom/carpet, corridor/shoe_rack, bedroom/wardrobe, bedroom/nightstand]}
  cleats: {aliases: [football_boots, soccer_cleats, studs, spikes, golf_shoes, climbing_shoes, cycling_shoes, ballet_shoes, dance_shoes], places: [garage/shoe_rack, corridor/shoe_rack, closet/shoe_rack, exercise_room/shelf]}
  kids_shoes: {aliases: [childrens_shoes, toddler_shoes, baby_shoes, school_shoes, kids_sneakers], places: [corridor/shoe_rack, childs_room/wardrobe, lobby/shoe_rack]}
  shoe_care: {aliases: [shoe_polish, shoe_brush, shoe_horn, shoehorn, shoe_trees, shoe_cleaner, shoelaces, insoles, shoe_spray], places: [corridor/shoe_rack, utility_room/shelf, closet/shelf]}
  # ===== accessories and jewellery =====
  necklace: {aliases: [chain, pendant, locket, choker, beads_necklace, pearl_necklace], places: [bedroom/jewelry_box, bedroom/dresser, bedroom/nightstand]}
  earrings: {aliases: [earring, studs_earrings, hoop_earrings, ear_cuff], places: [bedroom/jewelry_box, bedroom/dresser, bedroom/nightstand]}
  ring: {aliases: [rings, wedding_ring, engagement_ring, wedding_band, signet_ring], places: [bedroom/jewelry_box, bedroom/nightstand, bedroom/dresser, bathroom/bathroom_cabinet, bathroom/cabinet]}
  bracelet: {aliases: [bangle, bangles, cuff_bracelet, anklet, charm_bracelet, friendship_bracelet], places: [bedroom/jewelry_box, bedroom/dresser, bedroom/nightstand]}
  brooch: {aliases: [pin_badge, lapel_pin, cufflinks, cufflink, tie_clip, tie_pin], places: [bedroom/jewelry_box, bedroom/dresser]}
  wristwatch: {aliases: [watch, watches, wrist_watch, watch_box, pocket_watch], places: [bedroom/nightstand, bedroom/jewelry_box, bedroom/dresser]}
  smartwatch: {aliases: [fitness_tracker, fitbit, apple_watch, activity_tracker, smart_band], places: [bedroom/nightstand, home_office/desk, bedroom/dresser]}
  sunglasses: {aliases: [sunnies, shades, sun_glasses, sunglasses_case], places: [corridor/console_table, bedroom/dresser, lobby/console_table, bedroom/nightstand]}
  eyeglasses: {aliases: [glasses, spectacles, reading_glasses, glasses_case, specs, eyeglass_case, glasses_cloth], places: [bedroom/nightstand, home_office/desk, living_room/side_table, bedroom/dresser]}
  belt: {aliases: [belts, leather_belt, belt_buckle, suspenders, braces_clothing], places: [bedroom/wardrobe, bedroom/dresser, closet/wardrobe]}
  tie: {aliases: [necktie, neck_tie, bow_tie, ties, cravat], places: [bedroom/wardrobe, closet/wardrobe, bedroom/dresser]}
  hair_jewellery: {aliases: [tiara, hair_comb_decorative, fascinator, hair_slide], places: [bedroom/jewelry_box, bedroom/dresser]}
  # ===== bags =====
  handbag: {aliases: [purse, shoulder_bag, clutch, clutch_bag, crossbody_bag, tote_handbag, evening_bag], places: [corridor/coat_rack, bedroom/wardrobe, closet/shelf, corridor/console_table]}
  backpack: {aliases: [rucksack, school_bag, schoolbag, bookbag, daypack, knapsack, satchel], places: [corridor/coat_rack, bedroom/wardrobe, childs_room/wardrobe, closet/shelf, home_office/office_chair]}
  laptop_bag: {aliases: [briefcase, messenger_bag, computer_bag, laptop_sleeve, work_bag, portfolio_case], places: [home_office/desk, corridor/coat_rack, home_office/office_chair, closet/shelf]}
  gym_bag: {aliases: [duffel_bag, duffle_bag, sports_bag, holdall, kit_bag, weekend_bag], places: [closet/shelf, exercise_room/shelf, corridor/coat_rack, bedroom/wardrobe]}
  fanny_pack: {aliases: [bum_bag, waist_bag, belt_bag, sling_bag], places: [corridor/coat_rack, bedroom/wardrobe, closet/shelf]}
  # ===== keys, wallets, everyday carry =====
  keys: {aliases: [key, house_keys, keyring, key_ring, keychain, car_keys, key_fob, car_key, bunch_of_keys, spare_key, key_chain, keychains], places: ["*/key_rack", corridor/coat_rack, corridor/console_table, lobby/console_table, lobby/coat_rack]}
  wallet: {aliases: [billfold, card_holder, coin_purse, cardholder, money_clip], places: [corridor/console_table, bedroom/nightstand, lobby/console_table, bedroom/dresser]}
  id_card: {aliases: [passport, drivers_license, driving_licence, identity_card, id_badge, work_badge, lanyard, passport_holder], places: [home_office/filing_cabinet, home_office/cabinet, home_office/desk, bedroom/nightstand, corridor/console_table]}
  bank_card: {aliases: [credit_card, debit_card, gift_card, loyalty_card, travel_card, transit_card], places: [corridor/console_table, home_office/desk, bedroom/nightstand]}
  loose_change: {aliases: [coins, cash, banknotes, money, change_jar, piggy_bank, money_box], places: [bedroom/dresser, home_office/desk, corridor/console_table, childs_room/shelf]}
  umbrella: {aliases: [umbrellas, folding_umbrella, golf_umbrella, compact_umbrella, brolly, parasol_small], places: [corridor/umbrella_stand, lobby/umbrella_stand, corridor/coat_rack, lobby/coat_rack]}
  # ===== luggage and travel =====
  suitcase: {aliases: [luggage, rolling_suitcase, trolley_case, carry_on, carry_on_bag, hard_case_luggage, travel_bag], places: [storage_room/shelf, closet/shelf, bedroom/wardrobe, garage/garage_shelf]}
  travel_accessories: {aliases: [packing_cubes, luggage_tag, luggage_lock, travel_adapter, plug_adapter, travel_kit, luggage_scale, passport_wallet], places: [storage_room/storage_box, closet/shelf, home_office/desk, bedroom/dresser]}
  # ===== office and stationery =====
  pen: {aliases: [pens, ballpoint_pen, biro, gel_pen, fountain_pen, rollerball, pen_pot, pen_holder, pen_cup], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf, kitchen/kitchen_cabinet]}
  pencil: {aliases: [pencils, mechanical_pencil, pencil_case, pencil_pot, colored_pencils_single], places: [home_office/desk, childs_room/desk, home_office/shelf]}
  marker: {aliases: [markers, highlighter, highlighters, sharpie, permanent_marker, felt_tip, whiteboard_marker, dry_erase_marker], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf, childs_room/desk]}
  eraser: {aliases: [rubber_eraser, pencil_sharpener, sharpener, correction_fluid, tipp_ex, correction_tape, white_out], places: [home_office/desk, childs_room/desk, home_office/filing_cabinet, home_office/cabinet]}
  notebook: {aliases: [notebooks, notepad, note_pad, journal, jotter, exercise_book, composition_book, legal_pad, spiral_notebook, writing_pad], places: [home_office/desk, home_office/shelf, home_office/bookshelf, bedroom/nightstand]}
  sticky_notes: {aliases: [post_it_notes, post_its, post_it, memo_pad, index_cards, sticky_tabs, flash_cards], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, kitchen/kitchen_cabinet]}
  stapler: {aliases: [staples, staple_remover, hole_punch, paper_punch, heavy_duty_stapler], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf]}
  paper_clips: {aliases: [paperclip, paperclips, binder_clips, bulldog_clips, drawing_pins, thumbtacks, push_pins, rubber_bands, elastic_bands], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, kitchen/kitchen_cabinet]}
  scissors: {aliases: [pair_of_scissors, paper_scissors, office_scissors, craft_scissors_small], places: [home_office/desk, kitchen/kitchen_cabinet, kitchen/cabinet, home_office/filing_cabinet, utility_room/shelf]}
  tape: {aliases: [sticky_tape, scotch_tape, sellotape, tape_dispenser, masking_tape, washi_tape, double_sided_tape], places: [home_office/desk, kitchen/kitchen_cabinet, kitchen/cabinet, home_office/filing_cabinet, utility_room/shelf]}
  glue: {aliases: [glue_stick, pritt_stick, super_glue, pva_glue, craft_glue, glue_gun, hot_glue_gun, adhesive], places: [home_office/desk, playroom/shelf, utility_room/shelf, garage/tool_cabinet, garage/cabinet]}
  ruler: {aliases: [rulers, measuring_ruler, set_square, protractor, compass_maths, geometry_set], places: [home_office/desk, childs_room/desk, home_office/filing_cabinet, home_office/cabinet]}
  calculator: {aliases: [pocket_calculator, scientific_calculator, graphing_calculator, adding_machine], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, childs_room/desk]}
  desk_organizer: {aliases: [desk_tidy, letter_tray, in_tray, paper_tray, desk_caddy, magazine_file, file_sorter], places: [home_office/desk, home_office/shelf]}
  folder: {aliases: [file_folder, ring_binder, binder, lever_arch_file, document_wallet, plastic_wallet, expanding_file, hanging_file, manila_folder, presentation_folder], places: [home_office/filing_cabinet, home_office/cabinet, home_office/shelf, home_office/bookshelf, home_office/desk]}
  envelopes: {aliases: [envelope, padded_envelope, jiffy_bag, stamps, postage_stamps, address_labels, mailing_labels], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf]}
  printer_paper: {aliases: [a4_paper, copy_paper, ream_of_paper, paper_ream, printing_paper, letter_paper, cardstock, photo_paper], places: ["*/printer_stand", home_office/shelf, home_office/filing_cabinet, home_office/cabinet, storage_room/shelf]}
  printer_ink: {aliases: [ink_cartridge, toner_cartridge, printer_cartridge, toner, ink_refill], places: ["*/printer_stand", home_office/filing_cabinet, home_office/cabinet, home_office/shelf, home_office/desk]}
  stationery_set: {aliases: [writing_paper, letter_set, greeting_cards, thank_you_cards, blank_cards, postcards, notecards], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf]}
  planner: {aliases: [diary, agenda, day_planner, calendar, desk_calendar, wall_calendar, organiser_book], places: [home_office/desk, kitchen/counter, bedroom/nightstand, home_office/shelf]}
  whiteboard: {aliases: [dry_erase_board, cork_board, corkboard, pinboard, notice_board, bulletin_board, chalkboard, memo_board], places: [home_office/desk, home_office/shelf, kitchen/counter]}
  label_maker: {aliases: [label_printer, labeller, price_gun], places: [home_office/filing_cabinet, home_office/cabinet, home_office/shelf, home_office/desk]}
  shredder: {aliases: [paper_shredder, laminator, binding_machine, guillotine_paper, paper_trimmer], places: [home_office/desk, "*/printer_stand", home_office/shelf, home_office/filing_cabinet, home_office/cabinet]}
  desk_lamp: {aliases: [table_lamp, reading_lamp, study_lamp, task_lamp, clip_lamp, led_desk_lamp], places: [home_office/desk, bedroom/nightstand, living_room/side_table]}
  # ===== documents, mail and paperwork =====
  mail: {aliases: [letters, letter, post, unopened_mail, parcel_slip, postcard_received, junk_mail_unread], places: [corridor/console_table, lobby/console_table, home_office/desk, kitchen/counter]}
  bills: {aliases: [bill, invoice, invoices, receipts, receipt, bank_statement, statements, utility_bill, tax_forms, tax_return], places: [home_office/filing_cabinet, home_office/cabinet, home_office/desk, home_office/shelf]}
  important_documents: {aliases: [documents, document, paperwork, papers, birth_certificate, certificates, contract, deeds, insurance_papers, warranty, warranties, manuals, instruction_manual, user_manual, appliance_manual], places: [home_office/filing_cabinet, home_office/cabinet, home_office/safe, home_office/shelf, home_office/desk]}
  school_papers: {aliases: [homework, worksheets, school_reports, school_letter, permission_slip, assignment, coursework], places: [childs_room/desk, home_office/desk, home_office/filing_cabinet, home_office/cabinet, kitchen/counter]}
  address_book: {aliases: [phone_book, contact_book, rolodex, business_cards, business_card_holder], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf]}
  map: {aliases: [road_map, atlas, city_map, travel_guide, guidebook, ordnance_survey_map], places: [home_office/bookshelf, living_room/bookshelf, home_office/shelf, garage/garage_shelf]}
  # ===== paper goods and gift wrap =====
  gift_wrap: {aliases: [wrapping_paper, gift_bag, gift_bags, ribbon, gift_ribbon, gift_tags, tissue_paper, gift_box, bows], places: [storage_room/storage_box, storage_room/shelf, closet/shelf, home_office/filing_cabinet, home_office/cabinet]}
  cardboard: {aliases: [flattened_boxes, moving_boxes, packing_boxes, bubble_wrap, packing_peanuts, packing_tape, parcel_tape], places: [storage_room/shelf, garage/garage_shelf, storage_room/storage_box]}
  # ===== electronics: phones, chargers, cables =====
  smartphone: {aliases: [phone, mobile_phone, cell_phone, cellphone, iphone, android_phone, mobile], places: [bedroom/nightstand, home_office/desk, living_room/side_table, corridor/console_table]}
  phone_charger: {aliases: [charger, charging_cable, usb_charger, wall_charger, charger_plug, lightning_cable, usb_c_cable, phone_cable, charging_brick, wireless_charger, charging_pad], places: [bedroom/nightstand, home_office/desk, living_room/side_table, home_office/filing_cabinet, home_office/cabinet]}
  power_bank: {aliases: [portable_charger, battery_pack, external_battery, powerbank], places: [home_office/desk, bedroom/nightstand, home_office/filing_cabinet, home_office/cabinet]}
  cable: {aliases: [cables, usb_cable, hdmi_cable, ethernet_cable, network_cable, aux_cable, audio_cable, power_cord, power_cable, adapter_cable, cable_box_spares], places: [home_office/filing_cabinet, home_office/cabinet, home_office/desk, storage_room/storage_box, living_room/tv_stand]}
  extension_cord: {aliases: [extension_lead, power_strip, surge_protector, multi_plug, power_board, extension_cable, gang_socket], places: [home_office/desk, storage_room/shelf, garage/garage_shelf, utility_room/shelf]}
  landline_phone: {aliases: [cordless_phone, telephone, home_phone, phone_handset, answering_machine], places: [living_room/side_table, corridor/console_table, home_office/desk, kitchen/counter]}
  tablet: {aliases: [ipad, tablet_computer, android_tablet, kindle_fire, tablet_case, kids_tablet], places: [living_room/coffee_table, home_office/desk, bedroom/nightstand, living_room/side_table]}
  e_reader: {aliases: [ereader, kindle, kobo, ebook_reader], places: [bedroom/nightstand, living_room/side_table, home_office/desk, living_room/bookshelf]}
  # ===== computers and peripherals =====
  laptop: {aliases: [notebook_computer, macbook, chromebook, laptop_computer, ultrabook], places: [home_office/desk, living_room/coffee_table, bedroom/desk, bedroom/nightstand]}
  laptop_charger: {aliases: [laptop_power_adapter, power_adapter, ac_adapter, magsafe_charger, laptop_power_supply], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, bedroom/desk]}
  computer_mouse: {aliases: [mouse, wireless_mouse, gaming_mouse, trackpad, mouse_pad, mousepad, mouse_mat], places: [home_office/desk, bedroom/desk]}
  keyboard: {aliases: [computer_keyboard, wireless_keyboard, mechanical_keyboard, keyboard_cover], places: [home_office/desk, bedroom/desk]}
  computer_monitor: {aliases: [monitor, computer_screen, display_monitor, external_monitor, monitor_stand, laptop_stand], places: [home_office/desk, bedroom/desk]}
  desktop_computer: {aliases: [pc, computer, desktop_pc, computer_tower, imac, mini_pc, desktop, desktop_computer_tower], places: [home_office/desk, bedroom/desk]}
  webcam: {aliases: [web_camera, ring_light, microphone, usb_microphone, mic, podcast_mic], places: [home_office/desk, home_office/shelf, home_office/filing_cabinet, home_office/cabinet]}
  headphones: {aliases: [headphone, earphones, earbuds, airpods, headset, gaming_headset, wireless_earbuds, earbud_case, noise_cancelling_headphones], places: [home_office/desk, bedroom/nightstand, living_room/side_table, bedroom/desk]}
  usb_drive: {aliases: [flash_drive, memory_stick, thumb_drive, usb_stick, pen_drive, sd_card, memory_card, card_reader], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet]}
  external_hard_drive: {aliases: [hard_drive, external_drive, portable_ssd, backup_drive, nas_drive], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet, home_office/shelf]}
  printer: {aliases: [inkjet_printer, laser_printer, scanner, all_in_one_printer, photo_printer, three_d_printer, 3d_printer], places: ["*/printer_stand", home_office/desk, home_office/shelf, home_office/filing_cabinet, home_office/cabinet]}
  router: {aliases: [wifi_router, modem, wifi_extender, mesh_wifi, network_switch, broadband_router], places: [home_office/shelf, living_room/tv_stand, corridor/console_table, home_office/desk]}
  usb_hub: {aliases: [docking_station, dock, usb_adapter, dongle, hdmi_adapter, kvm_switch], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet]}
  desk_fan: {aliases: [usb_fan, table_fan, small_fan, handheld_fan], places: [home_office/desk, bedroom/nightstand, storage_room/shelf]}
  # ===== TV, audio and home electronics =====
  remote_control: {aliases: [remote, tv_remote, remote_controller, universal_remote, clicker, controller_remote, ac_remote, soundbar_remote], places: [living_room/coffee_table, living_room/tv_stand, living_room/sofa, television_room/coffee_table, television_room/tv_stand]}
  game_controller: {aliases: [gamepad, joystick, xbox_controller, ps5_controller, playstation_controller, joy_con, wii_remote, controller], places: [living_room/tv_stand, television_room/tv_stand, living_room/coffee_table, playroom/shelf]}
  game_console: {aliases: [games_console, playstation, xbox, nintendo_switch, switch_console, video_game_console, handheld_console, nintendo_ds, gameboy], places: [living_room/tv_stand, television_room/tv_stand, childs_room/shelf, playroom/shelf]}
  streaming_device: {aliases: [apple_tv, roku, fire_stick, chromecast, set_top_box, cable_box, tv_box, dvd_player, blu_ray_player, media_player], places: [living_room/tv_stand, television_room/tv_stand]}
  bluetooth_speaker: {aliases: [portable_speaker, wireless_speaker, smart_speaker, alexa, echo_dot, google_home, homepod, boombox, sonos], places: [living_room/shelf, living_room/tv_stand, bedroom/nightstand, kitchen/counter, home_office/desk]}
  radio: {aliases: [digital_radio, dab_radio, clock_radio, transistor_radio, portable_radio], places: [kitchen/counter, bedroom/nightstand, living_room/shelf]}
  record_player: {aliases: [turntable, gramophone, cd_player, cassette_player, amplifier, amp, av_receiver], places: [living_room/tv_stand, living_room/speaker_system, living_room/shelf, living_room/sideboard]}
  alarm_clock: {aliases: [clock, bedside_clock, digital_clock, desk_clock, sunrise_alarm, travel_clock], places: [bedroom/nightstand, home_office/desk, living_room/mantelpiece, living_room/shelf]}
  camera: {aliases: [digital_camera, dslr, mirrorless_camera, compact_camera, action_camera, gopro, camcorder, film_camera, polaroid_camera, instant_camera], places: [home_office/shelf, living_room/shelf, home_office/desk, bedroom/dresser]}
  camera_accessories: {aliases: [camera_lens, lens, tripod, camera_bag, camera_strap, camera_battery, lens_cap, selfie_stick, gimbal], places: [home_office/shelf, storage_room/shelf, home_office/filing_cabinet, home_office/cabinet, closet/shelf]}
  drone: {aliases: [quadcopter, camera_drone, rc_drone], places: [home_office/shelf, storage_room/shelf, garage/garage_shelf]}
  vr_headset: {aliases: [virtual_reality_headset, oculus, meta_quest, vr_goggles, virtual_reality_viewer, vr_viewer, cardboard_viewer, virtual_reality_goggles], places: [living_room/tv_stand, television_room/tv_stand, home_office/shelf, home_office/desk]}
  binoculars: {aliases: [field_glasses, opera_glasses, telescope, monocular, spotting_scope], places: [living_room/shelf, home_office/shelf, storage_room/shelf, corridor/console_table]}
  smart_home_device: {aliases: [smart_plug, smart_bulb_hub, smart_thermostat, doorbell_camera, security_camera, baby_monitor_camera, motion_sensor, smart_display], places: [home_office/shelf, living_room/shelf, home_office/desk]}
  television_accessories: {aliases: [tv_antenna, tv_aerial, wall_mount_bracket, tv_bracket, hdmi_switch], places: [living_room/tv_stand, storage_room/storage_box, home_office/filing_cabinet, home_office/cabinet]}
  # ===== media =====
  book: {aliases: [books, novel, paperback, hardback, hardcover_book, fiction_book, nonfiction_book, biography, library_book, textbook], places: [living_room/bookshelf, bedroom/bookshelf, home_office/bookshelf, bedroom/nightstand, "*/shelf"]}
  cookbook: {aliases: [recipe_book, cook_book, recipe_cards, recipe_folder], places: [kitchen/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, living_room/bookshelf, kitchen/counter]}
  childrens_book: {aliases: [picture_book, kids_book, board_book, bedtime_story_book, comic, comic_book, comics, graphic_novel, activity_book, colouring_book, coloring_book, sticker_book], places: [childs_room/bookshelf, childs_room/shelf, playroom/bookshelf, childs_room/nightstand]}
  reference_book: {aliases: [dictionary, encyclopedia, thesaurus, phrasebook, bible, religious_book, quran, hymn_book], places: [home_office/bookshelf, living_room/bookshelf, home_office/shelf, home_office/desk]}
  magazine: {aliases: [magazines, periodical, journal_magazine, catalogue, catalog, brochure, tv_guide], places: [living_room/coffee_table, living_room/shelf, living_room/side_table, home_office/shelf, living_room/bookshelf]}
  newspaper: {aliases: [newspapers, daily_paper, sunday_paper], places: [living_room/coffee_table, kitchen/kitchen_table, "*/recycling_bin", living_room/side_table]}
  photo_album: {aliases: [scrapbook, photo_book, album, photo_box, photographs, photos, printed_photos], places: [living_room/bookshelf, living_room/shelf, bedroom/bookshelf, storage_room/storage_box]}
  dvd: {aliases: [dvds, blu_ray, bluray, dvd_case, movie_disc, box_set, vhs_tape, video_cassette], places: [living_room/tv_stand, television_room/tv_stand, living_room/shelf, living_room/bookshelf]}
  video_game: {aliases: [video_games, game_cartridge, game_disc, console_game, switch_game, pc_game], places: [living_room/tv_stand, television_room/tv_stand, childs_room/shelf, playroom/shelf]}
  cd: {aliases: [cds, compact_disc, music_cd, cd_case, audiobook_cd, cassette_tape, cassette], places: [living_room/shelf, living_room/tv_stand, living_room/bookshelf]}
  vinyl_record: {aliases: [vinyl, record, records, lp, vinyl_album, single_record], places: [living_room/shelf, living_room/bookshelf, living_room/tv_stand, living_room/sideboard]}
  sheet_music: {aliases: [music_book, music_score, songbook, piano_book, tab_book], places: [living_room/piano, living_room/instrument_stand, living_room/bookshelf, home_office/shelf]}
  # ===== games and puzzles =====
  board_game: {aliases: [boardgame, board_games, monopoly, scrabble, chess_set, chess, checkers, draughts, backgammon, cluedo, game_box, family_game], places: [living_room/shelf, playroom/shelf, living_room/bookshelf, storage_room/shelf, living_room/tv_stand]}
  playing_cards: {aliases: [deck_of_cards, card_game, cards, poker_chips, uno_cards, trading_cards, pokemon_cards, tarot_cards], places: [living_room/shelf, living_room/tv_stand, playroom/shelf, living_room/side_table]}
  jigsaw_puzzle: {aliases: [puzzle, jigsaw, puzzle_box, rubiks_cube, rubik_cube, brain_teaser, puzzle_mat], places: [living_room/shelf, playroom/shelf, storage_room/shelf, childs_room/shelf]}
  dice: {aliases: [die, dice_set, dominoes, domino_set, mahjong_set, cribbage_board], places: [living_room/shelf, playroom/shelf, living_room/tv_stand]}
  # ===== toys =====
  teddy_bear: {aliases: [teddy, stuffed_animal, stuffed_toy, soft_toy, plush, plush_toy, plushie, cuddly_toy, stuffed_bear, stuffed_dog, stuffed_bunny], places: [childs_room/bed, childs_room/toy_box, playroom/toy_box, childs_room/shelf]}
  doll: {aliases: [dolls, barbie, baby_doll, rag_doll, fashion_doll, doll_clothes, dollhouse, dolls_house, doll_house], places: [childs_room/toy_box, playroom/toy_box, childs_room/shelf, playroom/shelf]}
  action_figure: {aliases: [action_figures, superhero_figure, figurine_toy, toy_soldier, toy_figures, lego_minifigure, collectible_figure], places: [childs_room/toy_box, playroom/toy_box, childs_room/shelf, playroom/shelf]}
  lego: {aliases: [legos, lego_bricks, lego_set, building_blocks, duplo, construction_toy, megablocks, k_nex, magnetic_tiles, magna_tiles], places: [playroom/toy_box, childs_room/toy_box, playroom/storage_box, childs_room/shelf]}
  toy_blocks: {aliases: [wooden_blocks, alphabet_blocks, stacking_blocks, stacking_cups, stacking_rings, shape_sorter, wood_block, wood_blocks, colored_wood_blocks, foam_brick, foam_blocks, toy_bricks], places: [playroom/toy_box, childs_room/toy_box, playroom/shelf]}
  toy_car: {aliases: [toy_cars, toy_truck, toy_vehicle, matchbox_car, hot_wheels, toy_train, train_set, toy_bus, toy_tractor, race_track, toy_airplane, toy_plane, toy_aeroplane, toy_boat, toy_helicopter], places: [playroom/toy_box, childs_room/toy_box, childs_room/shelf, playroom/shelf]}
  remote_control_car: {aliases: [rc_car, remote_control_toy, rc_truck, rc_helicopter, rc_boat], places: [playroom/shelf, childs_room/shelf, playroom/toy_box, garage/garage_shelf]}
  toy_ball: {aliases: [ball, bouncy_ball, rubber_ball, beach_ball, play_ball, stress_ball, ball_pit_balls], places: [playroom/toy_box, childs_room/toy_box, garage/storage_box]}
  puzzle_toy: {aliases: [wooden_puzzle, peg_puzzle, floor_puzzle, kids_puzzle], places: [playroom/shelf, childs_room/shelf, playroom/toy_box]}
  art_supplies: {aliases: [crayons, crayon, colored_pencils, coloured_pencils, felt_tips, felt_tip_pens, paints, watercolours, watercolors, poster_paint, finger_paint, paintbrush_kids, chalk, sidewalk_chalk, colouring_pens], places: [playroom/shelf, "*/craft_table", childs_room/desk, playroom/storage_box, childs_room/shelf]}
  play_dough: {aliases: [playdough, play_doh, modelling_clay, plasticine, kinetic_sand, slime, putty], places: [playroom/shelf, playroom/storage_box, childs_room/shelf]}
  toy_kitchen_set: {aliases: [play_food, toy_food, tea_party_set, toy_tea_set, play_kitchen, toy_cash_register, doctor_kit_toy, toy_tools], places: [playroom/toy_box, playroom/shelf, childs_room/toy_box]}
  dress_up_costume: {aliases: [costume, dress_up_clothes, fancy_dress, princess_dress, superhero_costume, halloween_costume, face_paint], places: [playroom/storage_box, childs_room/wardrobe, playroom/toy_box, storage_room/storage_box]}
  musical_toy: {aliases: [toy_drum, toy_xylophone, toy_piano, toy_guitar, kazoo, shaker_toy, tambourine_toy], places: [playroom/toy_box, childs_room/toy_box, playroom/shelf]}
  outdoor_toy: {aliases: [frisbee, kite, bubble_wand, bubbles, water_gun, water_pistol, super_soaker, skipping_rope, jump_rope, hula_hoop, sand_toys, bucket_and_spade, pool_float, inflatable_ring], places: [garage/storage_box, garage/garage_shelf, playroom/toy_box, storage_room/storage_box]}
  ride_on_toy: {aliases: [scooter, kick_scooter, balance_bike, tricycle, trike, ride_on_car, rocking_horse, wagon, pedal_car], places: [garage/carpet, garage/bike_rack, playroom/carpet, corridor/carpet]}
  toy_gun: {aliases: [nerf_gun, nerf_blaster, nerf_darts, foam_darts, toy_sword, toy_bow, lightsaber_toy], places: [playroom/toy_box, childs_room/toy_box, playroom/storage_box]}
  science_kit: {aliases: [chemistry_set, microscope, magnifying_glass, robot_kit, coding_robot, electronics_kit, crystal_growing_kit, globe], places: [childs_room/shelf, playroom/shelf, childs_room/desk, home_office/shelf]}
  fidget_toy: {aliases: [fidget_spinner, pop_it, fidget_cube, squishy, slinky, yo_yo, spinning_top, marbles], places: [childs_room/toy_box, playroom/toy_box, childs_room/desk, childs_room/shelf]}
  toy_animals: {aliases: [toy_dinosaur, dinosaur_toy, plastic_animals, farm_animals_toy, toy_horse, zoo_animals], places: [playroom/toy_box, childs_room/toy_box, childs_room/shelf]}
  play_tent: {aliases: [teepee, play_tunnel, kids_tent, ball_pit], places: [playroom/carpet, childs_room/carpet, storage_room/storage_box]}
  # ===== baby items =====
  baby_bottle: {aliases: [feeding_bottle, bottle_teat, teat, baby_bottles, bottle_steriliser, sterilizer, breast_pump, bottle_warmer], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, kitchen/dish_rack, kitchen/dishwasher]}
  baby_formula: {aliases: [infant_formula, formula_milk, formula_tin, baby_food, baby_food_jar, baby_cereal, puree_pouch, baby_snacks], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  pacifier: {aliases: [dummy, soother, binky, teether, teething_ring, teething_toy, pacifier_clip], places: [childs_room/changing_table, childs_room/bed, childs_room/dresser, childs_room/nightstand]}
  diapers: {aliases: [nappies, nappy, diaper, pull_ups, training_pants, swim_nappies, diaper_pack, nappy_pack], places: [childs_room/changing_table, childs_room/dresser, bathroom/bathroom_cabinet, bathroom/cabinet, childs_room/shelf]}
  diaper_cream: {aliases: [nappy_cream, rash_cream, baby_lotion, baby_oil, baby_powder, talcum_powder, baby_shampoo, baby_wash], places: [childs_room/changing_table, bathroom/bathroom_cabinet, bathroom/cabinet, childs_room/shelf]}
  changing_mat: {aliases: [changing_pad, nappy_mat, portable_changing_mat], places: [childs_room/changing_table, childs_room/dresser]}
  diaper_bag: {aliases: [nappy_bag, changing_bag, baby_bag], places: [childs_room/changing_table, corridor/coat_rack, childs_room/wardrobe]}
  baby_clothes: {aliases: [babygrow, baby_grow, sleepsuit, romper_suit, baby_vest, bodysuit, baby_onesie, bib, bibs, burp_cloth, baby_socks, baby_hat], places: [childs_room/dresser, childs_room/wardrobe, childs_room/changing_table, laundry_room/laundry_basket]}
  kids_clothes: {aliases: [childrens_clothes, kids_clothing, kids_t_shirt, kids_pyjamas, kids_jacket, kids_dress], places: [childs_room/dresser, childs_room/wardrobe, laundry_room/laundry_basket]}
  baby_monitor: {aliases: [video_baby_monitor, audio_monitor, baby_camera, parent_unit], places: [childs_room/nightstand, bedroom/nightstand, childs_room/dresser, childs_room/shelf]}
  night_light: {aliases: [nightlight, kids_lamp, star_projector, plug_in_night_light], places: [childs_room/nightstand, childs_room/shelf, bedroom/nightstand, corridor/console_table]}
  baby_carrier: {aliases: [baby_sling, baby_wrap, ergobaby, papoose, hip_seat], places: [childs_room/wardrobe, corridor/coat_rack, closet/shelf]}
  stroller: {aliases: [pram, pushchair, buggy, baby_stroller, travel_system, jogging_stroller], places: [corridor/carpet, lobby/carpet, garage/carpet, storage_room/carpet]}
  car_seat: {aliases: [baby_car_seat, booster_seat, infant_car_seat, child_car_seat], places: [garage/garage_shelf, corridor/carpet, storage_room/shelf]}
  high_chair: {aliases: [highchair, booster_chair, baby_seat, bouncer, baby_bouncer, baby_swing, play_gym], places: [kitchen/carpet, dining_room/carpet, playroom/carpet, childs_room/carpet]}
  potty: {aliases: [potty_chair, potty_seat, toilet_training_seat, step_stool_kids, toilet_trainer], places: [bathroom/toilet, bathroom/carpet, bathroom/bathroom_cabinet, bathroom/cabinet]}
  bath_toy: {aliases: [bath_toys, rubber_duck, rubber_ducky, bath_duck, baby_bath, baby_bathtub, bath_seat], places: [bathroom/bathtub, bathroom/shelf, bathroom/storage_box]}
  baby_bottle_brush: {aliases: [teat_brush, drying_rack_baby], places: [kitchen/sink, kitchen/counter, kitchen/dish_rack]}
  # ===== pet items =====
  dog_food: {aliases: [dog_kibble, dry_dog_food, wet_dog_food, dog_food_bag, dog_food_can, dog_treats, dog_biscuits, chew_stick, rawhide, dental_chew], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, utility_room/shelf, garage/garage_shelf]}
  cat_food: {aliases: [cat_kibble, dry_cat_food, wet_cat_food, cat_food_tin, cat_treats, cat_food_pouch], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, utility_room/shelf]}
  small_pet_food: {aliases: [fish_food, bird_seed, birdseed, hamster_food, rabbit_food, guinea_pig_food, hay, rabbit_pellets, reptile_food], places: [utility_room/shelf, pantry_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, garage/garage_shelf]}
  pet_bowl: {aliases: [dog_bowl, cat_bowl, water_bowl, food_bowl, pet_feeder, automatic_feeder, pet_water_fountain], places: [kitchen/carpet, utility_room/carpet, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dog_leash: {aliases: [leash, lead, dog_lead, retractable_leash, harness, dog_harness, dog_collar, collar, cat_collar, poop_bags, dog_poop_bags, dog_waste_bags], places: [corridor/coat_rack, lobby/coat_rack, corridor/console_table, utility_room/shelf]}
  pet_bed: {aliases: [dog_bed, cat_bed, dog_basket, pet_cushion, pet_blanket, dog_crate, crate_pad], places: [living_room/carpet, bedroom/carpet, utility_room/carpet, kitchen/carpet]}
  pet_toy: {aliases: [dog_toy, cat_toy, chew_toy, squeaky_toy, tennis_ball_dog, rope_toy, catnip_toy, laser_pointer_toy, cat_wand, kong], places: [living_room/storage_box, utility_room/storage_box, living_room/carpet, utility_room/shelf]}
  cat_litter: {aliases: [cat_litter_bag, litter, kitty_litter, litter_scoop, litter_tray_liners], places: [utility_room/shelf, bathroom/bathroom_cabinet, bathroom/cabinet, laundry_room/shelf, garage/garage_shelf]}
  litter_box: {aliases: [litter_tray, cat_tray, litter_box_covered], places: [utility_room/carpet, bathroom/carpet, laundry_room/carpet]}
  pet_carrier: {aliases: [cat_carrier, dog_carrier, pet_crate, travel_crate, pet_transport_box], places: [storage_room/shelf, garage/garage_shelf, utility_room/shelf]}
  pet_grooming: {aliases: [pet_brush, dog_brush, cat_brush, pet_shampoo, dog_shampoo, nail_clippers_pet, flea_treatment, flea_collar, grooming_kit, deshedding_tool], places: [utility_room/shelf, bathroom/bathroom_cabinet, bathroom/cabinet, utility_room/cabinet]}
  pet_medicine: {aliases: [worming_tablets, dewormer, pet_medication, tick_remover, pet_vitamins], places: [utility_room/cabinet, kitchen/kitchen_cabinet, kitchen/cabinet, bathroom/bathroom_cabinet]}
  aquarium_supplies: {aliases: [fish_tank_filter, aquarium_net, water_conditioner, aquarium_gravel, fish_net], places: [utility_room/shelf, storage_room/shelf, living_room/shelf]}
  small_pet_supplies: {aliases: [hamster_wheel, hamster_bedding, sawdust_bedding, bird_toy, cage_liner, water_bottle_pet, hutch_bedding], places: [utility_room/shelf, storage_room/shelf, garage/garage_shelf]}
  # ===== tools and hardware =====
  hammer: {aliases: [claw_hammer, mallet, rubber_mallet, sledgehammer, ball_peen_hammer], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf, storage_room/shelf]}
  screwdriver: {aliases: [screwdrivers, screwdriver_set, phillips_screwdriver, flathead_screwdriver, precision_screwdrivers, allen_key, allen_keys, hex_key, torx_driver], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, utility_room/shelf, storage_room/shelf]}
  wrench: {aliases: [spanner, adjustable_wrench, socket_set, ratchet, socket_wrench, pipe_wrench, torque_wrench, spanner_set], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf]}
  pliers: {aliases: [needle_nose_pliers, wire_cutters, wire_strippers, locking_pliers, vice_grips, side_cutters, crimping_tool], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, storage_room/shelf]}
  tape_measure: {aliases: [measuring_tape, tape_measurer, spirit_level, level, laser_level, stud_finder, try_square, carpenters_square], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, utility_room/shelf, storage_room/shelf]}
  power_drill: {aliases: [drill, cordless_drill, impact_driver, drill_driver, hammer_drill, drill_bits, drill_bit_set, electric_screwdriver], places: [garage/tool_cabinet, garage/cabinet, garage/garage_shelf, garage/workbench, storage_room/shelf]}
  power_saw: {aliases: [circular_saw, jigsaw_tool, mitre_saw, miter_saw, reciprocating_saw, table_saw, chainsaw], places: [garage/garage_shelf, garage/workbench, garage/tool_cabinet, garage/cabinet]}
  hand_saw: {aliases: [saw, hacksaw, coping_saw, pruning_saw_hand, tenon_saw], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf]}
  sander: {aliases: [orbital_sander, angle_grinder, heat_gun, rotary_tool, dremel, nail_gun, staple_gun, soldering_iron, multimeter, router_tool, planer], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, garage/workbench]}
  utility_knife: {aliases: [box_cutter, stanley_knife, craft_knife, exacto_knife, pocket_knife, multitool, multi_tool, swiss_army_knife, penknife], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, home_office/desk, utility_room/shelf]}
  chisel: {aliases: [chisels, wood_chisel, file_tool, rasp, wood_plane, awl, clamp, clamps, g_clamp, bench_vice], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf]}
  screws: {aliases: [screw, nails, nail, bolts, nuts_and_bolts, washers, wall_plugs, rawl_plugs, anchors, fixings, hardware_box, picture_hooks, cable_ties, zip_ties], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf, storage_room/storage_box]}
  duct_tape: {aliases: [gaffer_tape, gaffa_tape, electrical_tape, insulating_tape, painters_tape, pipe_tape, ptfe_tape, plumbers_tape], places: [garage/tool_cabinet, garage/cabinet, garage/garage_shelf, utility_room/shelf, storage_room/shelf]}
  paint: {aliases: [paint_can, paint_tin, emulsion, wall_paint, primer_paint, wood_stain, varnish, spray_paint, touch_up_paint, paint_tray], places: [garage/garage_shelf, storage_room/shelf, utility_room/shelf]}
  paintbrush: {aliases: [paint_brush, paint_roller, roller, decorating_brush, paint_scraper, putty_knife, filler_knife, dust_sheet, drop_cloth], places: [garage/garage_shelf, garage/workbench, storage_room/shelf]}
  sandpaper: {aliases: [sanding_block, sanding_sheets, glass_paper, wire_brush, steel_brush], places: [garage/tool_cabinet, garage/cabinet, garage/workbench, garage/garage_shelf]}
  wood_filler: {aliases: [caulk, silicone_sealant, sealant, caulking_gun, grout, polyfilla, spackle, epoxy, wood_glue, construction_adhesive, wd40, wd_40, lubricant_spray, oil_can, grease_gun], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, utility_room/shelf, storage_room/shelf]}
  ladder: {aliases: [step_ladder, stepladder, extension_ladder, folding_ladder, step_stool_ladder, kick_step], places: [garage/carpet, storage_room/carpet, utility_room/carpet, garage/garage_shelf]}
  work_gloves: {aliases: [gardening_gloves, garden_gloves, safety_gloves, leather_work_gloves], places: [garage/garage_shelf, garage/workbench, garage/tool_cabinet, garage/cabinet, utility_room/shelf]}
  safety_goggles: {aliases: [safety_glasses, protective_goggles, ear_defenders, ear_protectors, dust_mask, respirator, hard_hat, knee_pads, hi_vis_vest], places: [garage/tool_cabinet, garage/cabinet, garage/garage_shelf, garage/workbench]}
  flashlight: {aliases: [torch, head_torch, headlamp, lantern, camping_lantern, led_torch, work_light, wind_up_torch], places: [utility_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, garage/garage_shelf, bedroom/nightstand]}
  # ===== batteries, bulbs, electrical spares =====
  batteries: {aliases: [battery, aa_batteries, aaa_batteries, aa_battery, aaa_battery, button_battery, coin_cell, 9v_battery, rechargeable_batteries, battery_charger], places: [kitchen/kitchen_cabinet, kitchen/cabinet, home_office/filing_cabinet, utility_room/shelf, home_office/desk]}
  light_bulb: {aliases: [lightbulb, bulb, bulbs, led_bulb, spare_bulb, halogen_bulb, fluorescent_tube, fairy_light_bulbs], places: [utility_room/shelf, storage_room/shelf, garage/garage_shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  fuse: {aliases: [fuses, plug_fuse, spare_fuse, plug, electrical_plug, adaptor_plug, timer_plug, socket_adapter], places: [utility_room/shelf, garage/tool_cabinet, garage/cabinet, storage_room/storage_box]}
  # ===== safety items =====
  smoke_alarm: {aliases: [smoke_detector, carbon_monoxide_detector, co_alarm, fire_alarm_unit, heat_detector], places: [storage_room/shelf, utility_room/shelf, garage/garage_shelf]}
  fire_extinguisher: {aliases: [extinguisher, fire_blanket, fire_escape_ladder], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, garage/garage_shelf, utility_room/shelf]}
  emergency_kit: {aliases: [emergency_supplies, survival_kit, emergency_radio, go_bag, candles_emergency, emergency_blanket, space_blanket, water_purification_tablets], places: [utility_room/shelf, storage_room/shelf, garage/garage_shelf, corridor/wardrobe]}
  padlock: {aliases: [lock, combination_lock, bike_lock, cable_lock, chain_lock, door_wedge, door_stop, doorstop, child_safety_lock, cabinet_lock, baby_gate], places: [garage/tool_cabinet, garage/cabinet, storage_room/shelf, utility_room/shelf, garage/garage_shelf]}
  # ===== garden and outdoor =====
  garden_hose: {aliases: [hose, hosepipe, hose_reel, hose_nozzle, spray_nozzle, sprinkler, garden_sprinkler], places: [garden_shed/shelf, "*/garden_storage", garage/garage_shelf, garage/carpet, storage_room/shelf]}
  watering_can: {aliases: [plant_mister, spray_mister, watering_globe, indoor_watering_can], places: [garden_shed/shelf, garden_shed/potting_bench, garage/garage_shelf, utility_room/shelf, kitchen/sink]}
  garden_tools: {aliases: [trowel, hand_trowel, garden_fork, hand_fork, spade, shovel, rake, leaf_rake, hoe, garden_hoe, dibber, weeder, cultivator], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf, garage/tool_cabinet, "*/garden_storage"]}
  pruning_shears: {aliases: [secateurs, pruners, garden_shears, hedge_shears, loppers, hedge_trimmer, pruning_saw], places: [garden_shed/potting_bench, garden_shed/shelf, garage/tool_cabinet, garage/garage_shelf, garage/workbench]}
  lawn_mower: {aliases: [lawnmower, mower, strimmer, grass_trimmer, weed_whacker, leaf_blower, edger, lawn_edger, garden_vacuum], places: [garden_shed/carpet, garage/carpet, garage/garage_shelf, storage_room/carpet]}
  plant_pot: {aliases: [flower_pot, planter, terracotta_pot, empty_pot, pot_saucer, plant_saucer, seed_tray, propagator, hanging_basket], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf, storage_room/shelf, garage/workbench]}
  potting_soil: {aliases: [compost_bag, potting_compost, soil, potting_mix, fertilizer, fertiliser, plant_food, plant_feed, seeds_packet, seed_packets, flower_bulbs, bone_meal, slug_pellets, weed_killer, pesticide], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf, "*/garden_storage", storage_room/shelf]}
  bbq_tools: {aliases: [barbecue_tools, grill_brush, bbq_brush, bbq_spatula, charcoal, charcoal_bag, briquettes, lighter_fluid, firelighters, bbq_cover, grill_cover], places: ["*/barbecue", "*/garden_storage", garage/garage_shelf, garden_shed/shelf, storage_room/shelf]}
  patio_cushion: {aliases: [garden_cushion, outdoor_cushion, seat_pad, deck_chair_cushion, parasol, garden_umbrella, patio_umbrella, hammock], places: ["*/garden_storage", garden_shed/shelf, storage_room/shelf, garage/garage_shelf, storage_room/storage_box]}
  camping_gear: {aliases: [tent, camping_tent, camping_stove, camping_chair, folding_camp_chair, cool_box, cooler, cool_bag, picnic_blanket, picnic_basket, camp_cookware, gas_canister], places: [garage/garage_shelf, storage_room/shelf, storage_room/storage_box, closet/shelf]}
  bird_feeder: {aliases: [bird_table, bird_bath, bird_box, nest_box, squirrel_feeder, suet_balls], places: [garden_shed/shelf, "*/garden_storage", garage/garage_shelf, storage_room/shelf]}
  outdoor_decor: {aliases: [garden_gnome, solar_lights, solar_lantern, garden_ornament, wind_chime, wind_chimes, outdoor_lights, citronella_candle, garden_statue], places: ["*/garden_storage", garden_shed/shelf, garage/garage_shelf, storage_room/shelf, storage_room/storage_box]}
  snow_shovel: {aliases: [ice_scraper_shovel, snow_brush, rock_salt, grit, de_icing_salt, ice_melt, sledge, sled, toboggan], places: [garage/garage_shelf, garage/carpet, storage_room/shelf]}
  insect_repellent: {aliases: [bug_spray, mosquito_repellent, fly_spray, insect_spray, ant_bait, mouse_trap, mousetrap, fly_swatter, wasp_trap, mosquito_net], places: [utility_room/shelf, garage/garage_shelf, bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  # ===== car items =====
  car_care: {aliases: [car_wash, car_shampoo, car_wax, car_polish, windscreen_wash, screenwash, tyre_shine, car_sponge, car_cleaning_kit, wash_mitt_car], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, utility_room/shelf]}
  car_maintenance: {aliases: [motor_oil, engine_oil, antifreeze, coolant, brake_fluid, jerry_can, fuel_can, oil_funnel, tyre_pump, tire_inflator, air_compressor, tyre_gauge, tire_pressure_gauge], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, garage/workbench]}
  car_emergency: {aliases: [jump_leads, jumper_cables, jump_starter, tow_rope, warning_triangle, car_jack, jack, wheel_brace, tyre_iron, spare_tyre, snow_chains], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, garage/carpet]}
  car_accessories: {aliases: [ice_scraper, windscreen_scraper, sun_shade, windshield_sunshade, car_phone_holder, car_charger, dashcam, dash_cam, car_mats, car_organiser, roof_box, bike_carrier, parking_permit], places: [garage/garage_shelf, garage/tool_cabinet, garage/cabinet, storage_room/shelf]}
  # ===== sports and exercise =====
  yoga_mat: {aliases: [exercise_mat, pilates_mat, gym_mat, fitness_mat, yoga_block, yoga_strap, yoga_bolster, meditation_cushion], places: [exercise_room/shelf, exercise_room/carpet, bedroom/wardrobe, closet/shelf, living_room/storage_box]}
  dumbbell: {aliases: [dumbbells, hand_weights, free_weights, weight_plates, barbell, adjustable_dumbbells, ankle_weights, wrist_weights, weights], places: [exercise_room/weight_rack, exercise_room/carpet, exercise_room/shelf, garage/garage_shelf]}
  kettlebell: {aliases: [kettlebells, medicine_ball, slam_ball, weighted_vest, sandbag_weight], places: [exercise_room/weight_rack, exercise_room/carpet, exercise_room/shelf, garage/carpet]}
  resistance_bands: {aliases: [resistance_band, exercise_bands, loop_bands, pull_up_bar, ab_roller, ab_wheel, push_up_bars, grip_strengthener, hand_gripper, jump_rope_fitness], places: [exercise_room/shelf, exercise_room/storage_box, bedroom/wardrobe, closet/shelf]}
  foam_roller: {aliases: [massage_ball, massage_gun, massage_roller, trigger_point_ball, stretching_strap], places: [exercise_room/shelf, exercise_room/carpet, bedroom/wardrobe, living_room/storage_box]}
  exercise_ball: {aliases: [swiss_ball, stability_ball, gym_ball, balance_ball, bosu_ball, balance_board, step_platform, aerobic_step], places: [exercise_room/carpet, exercise_room/shelf, home_office/carpet]}
  sports_ball: {aliases: [football, soccer_ball, basketball, volleyball, rugby_ball, netball, american_football, basket_ball, foot_ball, soccer_balls, basketballs, footballs], places: [garage/storage_box, garage/garage_shelf, childs_room/toy_box, storage_room/storage_box]}
  tennis_racket: {aliases: [tennis_racquet, badminton_racket, squash_racket, tennis_balls, shuttlecock, shuttlecocks, table_tennis_bat, ping_pong_paddle, ping_pong_balls, pickleball_paddle, racquetball, squash_ball, tennis_ball], places: [garage/garage_shelf, storage_room/shelf, closet/shelf, exercise_room/shelf]}
  baseball_bat: {aliases: [baseball_glove, baseball_mitt, softball, cricket_bat, cricket_ball, hockey_stick, field_hockey_stick, lacrosse_stick, rounders_bat], places: [garage/garage_shelf, storage_room/shelf, garage/storage_box, closet/shelf]}
  golf_clubs: {aliases: [golf_bag, golf_club, golf_balls, golf_tees, putter, golf_glove, golf_ball, golf_bag_trolley], places: [garage/garage_shelf, storage_room/carpet, closet/carpet, garage/carpet]}
  bicycle: {aliases: [bike, mountain_bike, road_bike, kids_bike, e_bike, electric_bike, folding_bike], places: [garage/bike_rack, garage/carpet, storage_room/carpet, corridor/carpet]}
  bike_accessories: {aliases: [bike_helmet, cycling_helmet, helmet, bike_pump, bicycle_pump, bike_lights, bike_bell, panniers, bike_tools, inner_tube, puncture_repair_kit], places: [garage/garage_shelf, garage/bike_rack, garage/tool_cabinet, garage/cabinet, corridor/coat_rack]}
  skateboard: {aliases: [longboard, penny_board, roller_skates, rollerblades, inline_skates, ice_skates, skate_helmet, skate_pads], places: [garage/garage_shelf, storage_room/shelf, childs_room/wardrobe, garage/carpet]}
  ski_equipment: {aliases: [skis, ski_boots, ski_poles, snowboard, ski_goggles, ski_jacket, ski_gloves, ski_helmet], places: [storage_room/shelf, garage/garage_shelf, closet/shelf, storage_room/storage_box]}
  swimming_gear: {aliases: [swim_goggles, swimming_goggles, swim_cap, swimming_cap, nose_clip, snorkel, snorkel_set, flippers, swim_fins, kickboard, armbands, water_wings], places: [closet/shelf, bathroom/bathroom_cabinet, bathroom/cabinet, storage_room/shelf, bedroom/dresser]}
  boxing_gloves: {aliases: [punching_bag, punch_bag, boxing_pads, focus_mitts, hand_wraps, mma_gloves, skipping_rope_boxing], places: [exercise_room/shelf, exercise_room/weight_rack, garage/garage_shelf]}
  fishing_gear: {aliases: [fishing_rod, fishing_pole, fishing_reel, tackle_box, fishing_tackle, fishing_net, bait_box], places: [garage/garage_shelf, storage_room/shelf, garage/tool_cabinet, garage/cabinet]}
  hiking_gear: {aliases: [trekking_poles, walking_poles, hiking_backpack, climbing_harness, carabiner, climbing_rope, compass, gps_device, water_bladder], places: [storage_room/shelf, garage/garage_shelf, closet/shelf, storage_room/storage_box]}
  sports_accessories: {aliases: [shin_guards, shin_pads, sweatband, sweatbands, whistle, stopwatch, ball_pump, cones, training_cones, mouthguard_sports, sports_water_bottle, gym_gloves, lifting_belt], places: [exercise_room/shelf, garage/garage_shelf, closet/shelf, storage_room/storage_box]}
  gymnastics_mat: {aliases: [crash_mat, folding_exercise_mat, interlocking_floor_mats], places: [exercise_room/carpet, exercise_room/shelf, storage_room/carpet]}
  # ===== hobby, craft and sewing =====
  sewing_kit: {aliases: [sewing_box, needle_and_thread, needles, sewing_needles, thread, spool_of_thread, pins, pin_cushion, pincushion, thimble, seam_ripper, bobbins, safety_pins], places: [storage_room/shelf, living_room/shelf, home_office/shelf, bedroom/dresser, closet/shelf]}
  sewing_machine: {aliases: [overlocker, serger, embroidery_machine], places: ["*/craft_table", home_office/desk, storage_room/shelf, home_office/shelf, home_office/table]}
  fabric: {aliases: [fabric_scraps, cloth_fabric, material, felt, fabric_roll, fat_quarters, quilting_fabric, buttons, button_jar, zips, zippers, velcro, elastic, patches, iron_on_patches], places: [storage_room/storage_box, home_office/shelf, storage_room/shelf]}
  fabric_scissors: {aliases: [dressmaking_scissors, pinking_shears, rotary_cutter, cutting_mat, tailors_chalk, measuring_tape_sewing, tape_measure_sewing, dress_form, mannequin], places: [home_office/shelf, storage_room/shelf, home_office/desk, storage_room/storage_box]}
  knitting: {aliases: [yarn, wool, ball_of_yarn, ball_of_wool, knitting_needles, crochet_hook, crochet_hooks, knitting_bag, knitting_project, embroidery_hoop, embroidery_thread, cross_stitch], places: [living_room/storage_box, living_room/shelf, storage_room/storage_box, living_room/side_table]}
  painting_supplies: {aliases: [acrylic_paint, oil_paint, artist_paint, canvas, canvases, easel, paint_palette, artist_brushes, sketchbook, sketch_pad, drawing_pad, charcoal_pencils, pastels, art_pencils, drawing_pencils], places: ["*/craft_table", home_office/shelf, storage_room/shelf, playroom/shelf, home_office/desk]}
  craft_supplies: {aliases: [craft_kit, pipe_cleaners, pom_poms, googly_eyes, craft_paper, construction_paper, origami_paper, glitter, stickers, sequins, craft_beads, beads, stamps_ink, ink_pad, stencils, craft_foam], places: [playroom/shelf, "*/craft_table", playroom/storage_box, storage_room/storage_box, home_office/shelf]}
  model_kit: {aliases: [model_airplane, model_car_kit, model_ship, airfix_kit, model_paints, miniatures, wargaming_figures, model_railway], places: [home_office/shelf, "*/craft_table", storage_room/shelf, home_office/desk, playroom/shelf]}
  scrapbooking: {aliases: [scrapbook_supplies, cricut, cutting_machine, card_making_supplies, hole_punch_craft, paper_trimmer_craft, embossing_tool], places: ["*/craft_table", home_office/shelf, storage_room/storage_box, home_office/desk]}
  collection: {aliases: [stamp_collection, coin_collection, stamp_album, coin_album, collectibles, memorabilia, trophy, trophies, medal, medals, award, plaque], places: [living_room/shelf, home_office/shelf, living_room/bookshelf, bedroom/shelf, living_room/mantelpiece]}
  # ===== musical instruments and accessories =====
  guitar: {aliases: [acoustic_guitar, electric_guitar, bass_guitar, classical_guitar, ukulele, banjo, mandolin, guitar_case], places: [living_room/instrument_stand, bedroom/instrument_stand, home_office/instrument_stand, living_room/carpet, bedroom/wardrobe]}
  violin: {aliases: [viola, cello, fiddle, violin_case, violin_bow, double_bass], places: [living_room/instrument_stand, bedroom/wardrobe, living_room/shelf, home_office/shelf]}
  electronic_keyboard: {aliases: [electric_keyboard, music_keyboard, synthesizer, synth, midi_keyboard, keytar], places: [living_room/instrument_stand, bedroom/instrument_stand, home_office/desk, playroom/shelf]}
  wind_instrument: {aliases: [flute, recorder, clarinet, saxophone, trumpet, trombone, oboe, harmonica, piccolo, tin_whistle, instrument_case], places: [living_room/shelf, bedroom/shelf, living_room/instrument_stand, childs_room/shelf]}
  percussion: {aliases: [drum, drums, drum_kit, snare_drum, bongos, djembe, cajon, tambourine, maracas, xylophone, glockenspiel, drumsticks, drum_sticks], places: [living_room/carpet, playroom/shelf, living_room/shelf, garage/carpet]}
  music_accessories: {aliases: [guitar_picks, plectrum, plectrums, capo, guitar_strings, strings, tuner, guitar_tuner, metronome, rosin, reeds, valve_oil, guitar_strap, instrument_cable, guitar_amp, pedal, effects_pedal], places: [living_room/shelf, living_room/instrument_stand, home_office/desk, bedroom/shelf, living_room/piano]}
  # ===== decor =====
  vase: {aliases: [flower_vase, glass_vase, bud_vase, ceramic_vase, urn, decorative_jar], places: [living_room/shelf, dining_room/dining_table, living_room/console_table, living_room/mantelpiece, living_room/coffee_table]}
  fresh_flowers: {aliases: [flowers, bouquet, bunch_of_flowers, cut_flowers, flower_arrangement, roses, tulips], places: [dining_room/dining_table, living_room/coffee_table, kitchen/kitchen_table, living_room/console_table, living_room/side_table]}
  artificial_flowers: {aliases: [fake_flowers, silk_flowers, dried_flowers, artificial_plant, fake_plant, faux_plant, pampas_grass], places: [living_room/shelf, living_room/console_table, corridor/console_table, bedroom/dresser]}
  houseplant: {aliases: [potted_plant, plant, indoor_plant, house_plant, succulent, cactus, fern, monstera, snake_plant, spider_plant, orchid, peace_lily, pothos, bonsai], places: [living_room/plant_stand, living_room/windowsill, "*/windowsill", living_room/shelf, kitchen/windowsill]}
  herb_pot: {aliases: [potted_herbs, herb_garden, basil_plant, mint_plant, windowsill_herbs], places: [kitchen/windowsill, kitchen/counter, kitchen/plant_stand]}
  candle: {aliases: [candles, scented_candle, pillar_candle, tea_light, tealight, tealights, votive, candle_jar, taper_candle, wax_melt], places: [living_room/coffee_table, living_room/mantelpiece, living_room/shelf, dining_room/dining_table, bathroom/shelf]}
  candle_holder: {aliases: [candlestick, candlesticks, candelabra, tealight_holder, lantern_decorative, hurricane_lamp, candle_snuffer], places: [dining_room/dining_table, living_room/mantelpiece, living_room/shelf, dining_room/sideboard]}
  matches: {aliases: [matchbox, box_of_matches, lighter, candle_lighter, long_lighter, cigarette_lighter], places: [kitchen/kitchen_cabinet, kitchen/cabinet, living_room/mantelpiece, kitchen/counter, utility_room/shelf]}
  incense: {aliases: [incense_sticks, incense_holder, incense_burner, oil_burner, essential_oil_diffuser, aroma_diffuser, essential_oils, room_diffuser], places: [living_room/shelf, bedroom/dresser, living_room/side_table, bathroom/shelf]}
  picture_frame: {aliases: [photo_frame, framed_photo, frame, photo_in_frame, digital_photo_frame, family_photo], places: [living_room/shelf, living_room/mantelpiece, bedroom/nightstand, living_room/console_table, home_office/desk]}
  wall_art: {aliases: [painting, framed_picture, poster, art_print, canvas_print, wall_hanging, tapestry, framed_print, mirror, wall_mirror], places: [storage_room/shelf, living_room/console_table, storage_room/storage_box, corridor/console_table]}
  figurine: {aliases: [statue, statuette, sculpture, ornament, ornaments, knick_knack, trinket, decorative_object, porcelain_figure, buddha_statue, snow_globe, room_decor, table_top_decor, tabletop_decor, decor_piece, decorative_item, shelf_decor], places: [living_room/shelf, living_room/mantelpiece, living_room/bookshelf, living_room/sideboard, bedroom/dresser]}
  decorative_bowl: {aliases: [decorative_tray, catchall_tray, ornamental_bowl, potpourri, potpourri_bowl, centerpiece, centrepiece], places: [living_room/coffee_table, dining_room/dining_table, corridor/console_table, living_room/console_table, living_room/sideboard]}
  table_lamp_decor: {aliases: [lamp, bedside_lamp, lava_lamp, salt_lamp, himalayan_salt_lamp, accent_lamp, lamp_shade, lampshade], places: [living_room/side_table, bedroom/nightstand, living_room/console_table, home_office/desk]}
  floor_lamp: {aliases: [standing_lamp, standard_lamp, arc_lamp, uplighter, torchiere], places: [living_room/carpet, bedroom/carpet, home_office/carpet]}
  wall_clock: {aliases: [mantel_clock, cuckoo_clock, carriage_clock, kitchen_clock], places: [living_room/mantelpiece, living_room/shelf, kitchen/shelf, living_room/console_table]}
  bookends: {aliases: [book_end, book_ends, magazine_rack, magazine_holder, magazine_basket], places: [living_room/bookshelf, home_office/bookshelf, living_room/shelf, living_room/carpet]}
  decorative_box: {aliases: [keepsake_box, memory_box, trinket_tin, wooden_box, storage_basket_decor, decorative_basket, wicker_storage_basket], places: [living_room/shelf, bedroom/dresser, living_room/bookshelf, bedroom/shelf]}
  curtains: {aliases: [curtain, drapes, net_curtains, blinds, roller_blind, curtain_tieback, curtain_rod, curtain_pole], places: [storage_room/storage_box, bedroom/wardrobe, bathroom/bathroom_cabinet, bathroom/cabinet, storage_room/shelf]}
  rug_small: {aliases: [small_rug, runner, hallway_runner, sheepskin_rug, faux_fur_rug, welcome_mat, entrance_mat], places: [living_room/carpet, corridor/carpet, bedroom/carpet, lobby/carpet]}
  # ===== seasonal and party =====
  christmas_decorations: {aliases: [christmas_ornaments, baubles, bauble, tinsel, christmas_lights, fairy_lights, string_lights, christmas_wreath, wreath, nativity_set, advent_calendar, christmas_stocking, stocking_christmas, tree_topper, artificial_christmas_tree], places: [storage_room/storage_box, storage_room/shelf, garage/garage_shelf, closet/shelf]}
  halloween_decorations: {aliases: [pumpkin_decoration, jack_o_lantern, halloween_props, fake_cobweb, halloween_lights, trick_or_treat_bucket], places: [storage_room/storage_box, storage_room/shelf, garage/garage_shelf]}
  easter_decorations: {aliases: [easter_basket, easter_eggs_decorative, plastic_eggs, easter_bunny_decoration, seasonal_decor, holiday_decorations], places: [storage_room/storage_box, storage_room/shelf, closet/shelf]}
  party_supplies: {aliases: [balloons, balloon, party_hats, party_hat, bunting, streamers, banner, birthday_banner, confetti, party_poppers, party_bags, pinata, birthday_candles, cake_candles, party_decorations, table_confetti], places: [storage_room/storage_box, storage_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet, closet/shelf]}
  gift: {aliases: [present, wrapped_gift, wrapped_present, birthday_present, christmas_present, unopened_gift], places: [bedroom/wardrobe, closet/shelf, living_room/coffee_table, storage_room/shelf]}
  greeting_card: {aliases: [birthday_card, christmas_card, card, greetings_card, invitation, wedding_invitation, thank_you_card_received], places: [living_room/mantelpiece, living_room/shelf, corridor/console_table, home_office/desk]}
  # ===== heating, cooling and household appliances (portable) =====
  portable_heater: {aliases: [space_heater, electric_heater, fan_heater, oil_heater, radiator_heater, convector_heater], places: [storage_room/shelf, utility_room/carpet, living_room/carpet, storage_room/carpet]}
  electric_fan: {aliases: [fan, pedestal_fan, tower_fan, floor_fan, box_fan, standing_fan, air_cooler], places: [storage_room/carpet, bedroom/carpet, living_room/carpet, storage_room/shelf]}
  humidifier: {aliases: [dehumidifier, air_purifier, air_filter, hepa_filter, ioniser, humidifier_filter], places: [bedroom/carpet, living_room/carpet, bedroom/nightstand, utility_room/shelf]}
  mending_pile: {aliases: [repair_items, things_to_fix], places: [utility_room/shelf, storage_room/shelf, laundry_room/shelf]}
  spare_parts: {aliases: [spare_buttons, replacement_parts, spare_keys_box, furniture_feet, felt_pads, cabinet_handles, hinges, drawer_knobs], places: [garage/tool_cabinet, garage/cabinet, utility_room/shelf, storage_room/storage_box]}
  # ===== personal / hobby misc =====
  cigarettes: {aliases: [cigarette_pack, tobacco, rolling_papers, vape, e_cigarette, vape_pen, vape_juice, ashtray, cigar, cigars, pipe_tobacco], places: [corridor/console_table, living_room/side_table, kitchen/kitchen_cabinet, kitchen/cabinet, garage/garage_shelf]}
  gaming_accessories: {aliases: [charging_dock_controller, controller_charger, game_case, console_stand, steering_wheel_controller, racing_wheel, fight_stick], places: [living_room/tv_stand, television_room/tv_stand, playroom/shelf, home_office/shelf]}
  wine_accessories: {aliases: [wine_stopper, bottle_stopper, wine_aerator, wine_pourer, ice_bucket, wine_cooler_sleeve, cocktail_set, bar_tools, muddler, cocktail_strainer], places: [dining_room/bar_cabinet, kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard, living_room/bar_cabinet]}
  tea_accessories: {aliases: [tea_infuser, tea_strainer, tea_ball, tea_cosy, tea_cozy, coffee_filters, coffee_filter_papers, coffee_scoop, tamper, milk_jug_frothing, coffee_canister], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, kitchen/coffee_machine]}
  lunch_gear: {aliases: [lunch_bag, insulated_lunch_bag, ice_pack_lunch, snack_pot, kids_lunchbox, sandwich_box, food_flask], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter, pantry_room/shelf]}
  reusable_straw: {aliases: [metal_straws, silicone_straws, straw_cleaner, reusable_cutlery_set, bamboo_cutlery], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/utensil_holder]}
  # ===== rubbish =====
  empty_can: {aliases: [empty_soda_can, empty_beer_can, crushed_can, used_can, empty_tin, empty_tin_can, aluminium_can], rubbish: true, places: ["*/recycling_bin", kitchen/recycling_bin, kitchen/trash_can]}
  empty_bottle: {aliases: [empty_plastic_bottle, empty_water_bottle, empty_glass_bottle, empty_wine_bottle, empty_beer_bottle, plastic_bottle_empty, used_bottle], rubbish: true, places: ["*/recycling_bin", kitchen/recycling_bin, kitchen/trash_can]}
  empty_carton: {aliases: [empty_milk_carton, empty_juice_carton, tetra_pak, empty_egg_carton, empty_cereal_box, empty_box, empty_packaging], rubbish: true, places: ["*/recycling_bin", kitchen/recycling_bin, kitchen/trash_can]}
  empty_jar: {aliases: [empty_glass_jar, used_jar, empty_sauce_jar, empty_yogurt_pot, empty_food_container], rubbish: true, places: ["*/recycling_bin", kitchen/recycling_bin, kitchen/trash_can]}
  used_tissue: {aliases: [used_tissues, dirty_tissue, snotty_tissue, used_napkin, dirty_napkin, used_paper_towel, used_cotton_pad, used_cotton_bud], rubbish: true, places: ["*/trash_can", bathroom/trash_can, bedroom/trash_can]}
  food_wrapper: {aliases: [wrapper, candy_wrapper, sweet_wrapper, chocolate_wrapper, crisp_packet_empty, empty_chip_bag, snack_wrapper, plastic_wrapper, plastic_film, cling_film_used, packaging_plastic], rubbish: true, places: ["*/trash_can", kitchen/trash_can]}
  food_scraps: {aliases: [food_waste, leftovers_scraped, banana_peel, banana_skin, apple_core, orange_peel, fruit_peel, vegetable_peelings, eggshells, egg_shells, coffee_grounds, used_tea_bag, used_teabag, rotten_fruit, moldy_bread, mouldy_food, bones], rubbish: true, places: [kitchen/compost_bin, kitchen/trash_can]}
  waste_paper: {aliases: [scrap_paper, crumpled_paper, paper_scraps, junk_mail, flyer, flyers, leaflet, leaflets, old_newspaper, old_magazine, used_envelope, torn_paper, shredded_paper], rubbish: true, places: ["*/recycling_bin", home_office/trash_can, "*/trash_can"]}
  cardboard_waste: {aliases: [empty_cardboard_box, delivery_box, amazon_box, shipping_box, pizza_box, empty_pizza_box, toilet_roll_tube, paper_towel_tube, cardboard_tube], rubbish: true, places: ["*/recycling_bin", kitchen/recycling_bin, garage/recycling_bin]}
  disposable_cup: {aliases: [used_paper_cup, takeaway_cup, coffee_cup_disposable, used_plastic_cup, plastic_lid, drinking_straw_used, used_straw, takeaway_container, used_paper_plate, used_plastic_cutlery], rubbish: true, places: ["*/trash_can", kitchen/trash_can, kitchen/recycling_bin]}
  receipt_waste: {aliases: [old_receipt, till_receipt, parking_ticket_used, used_ticket, old_ticket, price_tag, clothing_tag, sticker_backing], rubbish: true, places: ["*/trash_can", home_office/trash_can]}
  broken_item: {aliases: [broken_glass, broken_plate, shards, broken_toy, broken_pen, dead_pen, dried_up_marker, broken_umbrella, broken_headphones], rubbish: true, places: ["*/trash_can", kitchen/trash_can, garage/trash_can]}
  used_battery: {aliases: [dead_battery, dead_batteries, used_batteries, flat_battery, spent_battery], rubbish: true, places: [utility_room/recycling_bin, garage/recycling_bin, kitchen/kitchen_cabinet, kitchen/cabinet]}
  dead_bulb: {aliases: [blown_bulb, broken_bulb, burnt_out_bulb, used_light_bulb], rubbish: true, places: [garage/recycling_bin, utility_room/trash_can, "*/trash_can"]}
  used_diaper: {aliases: [dirty_diaper, dirty_nappy, used_nappy, soiled_nappy, nappy_sack], rubbish: true, places: [childs_room/trash_can, bathroom/trash_can, "*/trash_can"]}
  used_razor_blade: {aliases: [old_razor, used_razor, disposable_razor_used, old_toothbrush, empty_toothpaste_tube, empty_shampoo_bottle, empty_bottle_toiletry, used_wipe, used_wet_wipe, used_mask], rubbish: true, places: [bathroom/trash_can, "*/trash_can", "*/recycling_bin"]}
  dust_and_debris: {aliases: [dirt, dust, crumbs, lint, hair_clump, sweepings, vacuum_bag, full_vacuum_bag, dryer_lint], rubbish: true, places: ["*/trash_can", utility_room/trash_can, garage/trash_can]}
  cigarette_butt: {aliases: [cigarette_end, ash, ashes, used_match, burnt_match, spent_match], rubbish: true, places: ["*/trash_can", garage/trash_can]}
  garden_waste: {aliases: [dead_leaves, grass_clippings, dead_flowers, wilted_flowers, weeds, pruned_branches, twigs, dead_plant], rubbish: true, places: [kitchen/compost_bin, garage/compost_bin, garage/trash_can, "*/trash_can"]}
  donation_clothes: {aliases: [clothes_to_donate, donation_bag, charity_bag, outgrown_clothes, worn_out_clothes], places: [storage_room/storage_box, closet/storage_box, garage/storage_box]}
  # ===== more food and drink =====
  miso: {aliases: [miso_paste, white_miso, red_miso], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  tahini: {aliases: [tahini_jar, sesame_paste], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  ghee: {aliases: [clarified_butter], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  lard: {aliases: [suet, shortening, beef_dripping, vegetable_shortening], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  buttermilk: {aliases: [kefir, cultured_milk], places: [kitchen/fridge]}
  coconut_water: {aliases: [coconut_water_carton], places: [pantry_room/shelf, kitchen/fridge, kitchen/kitchen_cabinet]}
  protein_powder: {aliases: [whey_protein, protein_tub, protein_powder_tub, mass_gainer], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, exercise_room/shelf]}
  sushi: {aliases: [sushi_roll, sashimi, sushi_box, onigiri], places: [kitchen/fridge]}
  pizza: {aliases: [pizza_slice, whole_pizza, takeaway_pizza, slice_of_pizza], places: [kitchen/fridge]}
  quiche: {aliases: [savoury_pie, pasty, pork_pie, sausage_roll, meat_pie], places: [kitchen/fridge]}
  pate: {aliases: [liver_pate, terrine, foie_gras], places: [kitchen/fridge]}
  fruit_salad: {aliases: [cut_fruit, fruit_platter, chopped_fruit, sliced_fruit], places: [kitchen/fridge]}
  corn: {aliases: [sweetcorn, corn_cob, ear_of_corn], places: [kitchen/fridge, kitchen/counter]}
  bean_sprouts: {aliases: [alfalfa_sprouts, microgreens, cress], places: [kitchen/fridge]}
  artichoke: {aliases: [artichokes, fennel, okra, kohlrabi], places: [kitchen/fridge]}
  edamame: {aliases: [frozen_edamame, soy_beans], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  coconut: {aliases: [whole_coconut], places: [kitchen/counter, pantry_room/shelf]}
  exotic_fruit: {aliases: [pomegranate, figs, fig, passion_fruit, lychee, lychees, dragon_fruit, persimmon, guava, plantain, star_fruit], places: [kitchen/counter, kitchen/fridge, kitchen/kitchen_table]}
  rhubarb: {aliases: [rhubarb_stalks], places: [kitchen/fridge]}
  crumpets: {aliases: [crumpet, pikelets, scones, scone, teacakes, hot_cross_buns], places: [kitchen/bread_bin, kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  pancakes: {aliases: [pancake, crepes, waffles, cooked_pancakes], places: [kitchen/fridge, kitchen/kitchen_cabinet]}
  jerky: {aliases: [beef_jerky, biltong, meat_snack, meat_sticks], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  seaweed: {aliases: [nori, seaweed_snack, nori_sheets, kelp], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  antipasti: {aliases: [sun_dried_tomatoes, sundried_tomatoes, roasted_peppers, artichoke_hearts, marinated_olives], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  gelatin: {aliases: [gelatine, jelly_crystals, custard_powder, agar, jello_mix], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  ice_cream_cones: {aliases: [wafer_cones, waffle_cones, ice_cream_wafers], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  cordial: {aliases: [squash_drink, fruit_squash, juice_concentrate, drink_concentrate], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf, kitchen/fridge]}
  milkshake: {aliases: [milkshake_bottle, chocolate_milk, flavoured_milk, strawberry_milk], places: [kitchen/fridge]}
  condiment_sauces: {aliases: [horseradish, horseradish_sauce, wasabi, mint_sauce, cranberry_sauce, tartare_sauce], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  yeast_extract: {aliases: [marmite, vegemite, bovril], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  lemon_curd: {aliases: [fruit_curd], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  frozen_dessert: {aliases: [frozen_cheesecake, frozen_pie, frozen_pastry, frozen_puff_pastry, frozen_cake], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  asian_spirits: {aliases: [sake, soju, baijiu, mead], places: [dining_room/bar_cabinet, kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  egg_substitute: {aliases: [egg_replacer, liquid_egg, egg_whites_carton], places: [kitchen/fridge]}
  plant_based_meat: {aliases: [veggie_burgers, vegan_sausages, meat_substitute, quorn, seitan], places: [kitchen/fridge, kitchen/freezer]}
  chilled_dough: {aliases: [croissant_dough, pizza_base, crescent_rolls], places: [kitchen/fridge]}
  prepared_meal: {aliases: [meal_kit, ready_salad, soup_pot_chilled, pasta_salad], places: [kitchen/fridge]}
  snack_pack: {aliases: [lunchbox_snacks, yogurt_tube, cheese_strings, cheese_sticks], places: [kitchen/fridge]}
  rice_pudding: {aliases: [tapioca, semolina_pudding], places: [kitchen/fridge, kitchen/kitchen_cabinet]}
  cooking_wine: {aliases: [mirin, sherry_cooking, marsala], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  flavouring_syrup: {aliases: [coffee_syrup, vanilla_syrup, cocktail_syrup, grenadine, bitters], places: [dining_room/bar_cabinet, kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/coffee_machine]}
  breakfast_pastries: {aliases: [pop_tarts, toaster_pastries, breakfast_biscuits], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  soup_mix: {aliases: [packet_soup, instant_soup, cup_a_soup], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  sauce_mix: {aliases: [gravy_packet, sauce_sachet, cheese_sauce_mix], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  baking_nuts: {aliases: [ground_almonds, desiccated_coconut, flaked_almonds], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  sweet_spreads: {aliases: [dulce_de_leche, caramel_sauce, chocolate_sauce], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/fridge]}
  crisp_bread_snacks: {aliases: [rice_crackers, puffed_rice_cakes, corn_cakes], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  pickled_eggs: {aliases: [pickled_onions, pickled_beetroot, pickled_cucumbers], places: [kitchen/fridge, kitchen/kitchen_cabinet]}
  fresh_pesto: {aliases: [fresh_sauce, chilled_sauce, fresh_salsa], places: [kitchen/fridge]}
  # ===== kitchen gear =====
  salad_spinner_bowl: {aliases: [salad_spinner_lid], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  mandoline: {aliases: [mandoline_slicer, vegetable_slicer, egg_slicer, apple_corer], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  kitchen_utensil_set: {aliases: [utensil_set, cooking_utensils, kitchen_tools], places: [kitchen/utensil_holder, kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  serving_spoon_set: {aliases: [salad_server_set, ladle_set], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet, dining_room/sideboard]}
  oven_thermometer: {aliases: [fridge_thermometer], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  spice_grinder_electric: {aliases: [electric_pepper_mill, electric_salt_grinder], places: [kitchen/spice_rack, kitchen/counter, kitchen/kitchen_cabinet]}
  butter_dish_lid: {aliases: [butter_keeper, butter_bell], places: [kitchen/fridge, kitchen/counter, kitchen/kitchen_cabinet]}
  bread_knife_board: {aliases: [bread_slicer, bread_crate], places: [kitchen/bread_bin, kitchen/kitchen_cabinet, kitchen/cabinet]}
  lunch_box_kids: {aliases: [bento_lunchbox, snack_box, kids_snack_container], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher]}
  egg_poacher: {aliases: [egg_cooker, egg_ring, egg_separator], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  sushi_mat: {aliases: [sushi_kit, rice_paddle], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  cocktail_shaker_set: {aliases: [boston_shaker, bar_spoon], places: [dining_room/bar_cabinet, kitchen/kitchen_cabinet, kitchen/cabinet]}
  wine_rack_small: {aliases: [countertop_wine_rack], places: [kitchen/counter, dining_room/sideboard]}
  fondue_set: {aliases: [raclette, raclette_grill, fondue_pot], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet, storage_room/shelf]}
  tagine: {aliases: [paella_pan, clay_pot], places: [kitchen/kitchen_cabinet:lower, kitchen/cabinet]}
  popsicle_molds: {aliases: [ice_lolly_moulds, ice_molds], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/freezer]}
  jelly_mold: {aliases: [cake_mould, silicone_mould, chocolate_mould], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  cheese_slicer: {aliases: [cheese_plane, cheese_knives_set], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  nutcracker: {aliases: [nut_cracker, lobster_cracker, seafood_tools], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  pastry_blender: {aliases: [dough_scraper, bench_scraper, bowl_scraper], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  cake_tester: {aliases: [cake_leveller, cake_turntable, icing_spatula], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  kitchen_brush: {aliases: [vegetable_brush, mushroom_brush], places: [kitchen/sink, kitchen/kitchen_cabinet, kitchen/cabinet]}
  sink_caddy: {aliases: [sponge_holder, sink_organiser, sink_tidy], places: [kitchen/sink, kitchen/counter]}
  dish_soap_dispenser: {aliases: [soap_pump_kitchen], places: [kitchen/sink, kitchen/counter]}
  paper_towel_stand: {aliases: [kitchen_roll_holder], places: [kitchen/counter, kitchen/kitchen_cabinet]}
  produce_bag: {aliases: [vegetable_bag, mesh_produce_bag], places: [kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  food_cover: {aliases: [mesh_food_cover, plate_cover, splatter_guard, microwave_cover], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  oil_sprayer: {aliases: [oil_mister, oil_dispenser, vinegar_cruet], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  herb_keeper: {aliases: [herb_saver, produce_saver], places: [kitchen/fridge]}
  egg_holder: {aliases: [egg_rack, egg_tray_fridge], places: [kitchen/fridge, kitchen/counter]}
  ice_bucket_tongs: {aliases: [ice_tongs, ice_scoop], places: [dining_room/bar_cabinet, kitchen/kitchen_cabinet:drawer, kitchen/cabinet]}
  cocktail_napkins: {aliases: [beverage_napkins, party_napkins], places: [kitchen/kitchen_cabinet, kitchen/cabinet, dining_room/sideboard]}
  # ===== bathroom =====
  toilet_roll_storage: {aliases: [toilet_roll_basket, toilet_paper_stand, spare_roll_holder], places: [bathroom/shelf, bathroom/bathroom_cabinet, bathroom/cabinet]}
  bath_pillow: {aliases: [bath_tray, bath_caddy_tray, bath_bridge], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet]}
  shower_head: {aliases: [hand_shower, shower_hose], places: [bathroom/bathtub, bathroom/bathroom_cabinet]}
  foot_spa: {aliases: [foot_bath, foot_massager], places: [bathroom/bathroom_cabinet, bathroom/cabinet, storage_room/shelf]}
  pumice_stone: {aliases: [pumice, foot_scrubber, callus_remover], places: [bathroom/bathtub, bathroom/shelf, bathroom/bathroom_cabinet]}
  hair_removal: {aliases: [wax_strips, epilator, depilatory_cream, hair_removal_cream, ipl_device], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser]}
  beard_comb: {aliases: [moustache_comb, beard_brush, moustache_wax], places: [bathroom/bathroom_cabinet, bathroom/shelf, bedroom/dresser]}
  hair_clipper: {aliases: [hair_clippers, clippers_hair], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/dresser]}
  dental_care_kit: {aliases: [whitening_strips, teeth_whitening_kit], places: [bathroom/bathroom_cabinet, bathroom/cabinet]}
  bath_caddy: {aliases: [shower_caddy_basket], places: [bathroom/bathtub, bathroom/shelf]}
  bathroom_bin_liners: {aliases: [small_bin_bags], places: [bathroom/bathroom_cabinet, bathroom/cabinet, utility_room/shelf]}
  soap_refill_pouch: {aliases: [hand_wash_refill, shower_gel_refill], places: [bathroom/bathroom_cabinet, bathroom/cabinet, storage_room/shelf]}
  cotton_bud_holder: {aliases: [qtip_holder, apothecary_jar], places: [bathroom/shelf, bathroom/bathroom_cabinet]}
  toothpaste_dispenser: {aliases: [toothbrush_stand], places: [bathroom/sink, bathroom/shelf]}
  shower_toys: {aliases: [bath_crayons, bath_letters, foam_bath_letters], places: [bathroom/bathtub, bathroom/shelf]}
  razor_stand: {aliases: [razor_holder], places: [bathroom/shelf, bathroom/sink, bathroom/bathroom_cabinet]}
  tissue_holder: {aliases: [tissue_box_cover], places: [bathroom/shelf, bedroom/nightstand]}
  sanitary_bin: {aliases: [feminine_hygiene_bin], places: [bathroom/trash_can]}
  # ===== bedroom and clothing =====
  underwear_organiser: {aliases: [drawer_divider, sock_organiser, drawer_organizer], places: [bedroom/dresser, bedroom/wardrobe]}
  mattress_pad: {aliases: [mattress_cover, mattress_encasement], places: ["*/linen_cabinet", bedroom/wardrobe, bedroom/bed]}
  bedskirt: {aliases: [bed_skirt, valance, dust_ruffle], places: ["*/linen_cabinet", bedroom/wardrobe, bedroom/bed]}
  nightwear_robe: {aliases: [silk_robe, kimono], places: [bedroom/wardrobe, bathroom/towel_rack, bedroom/coat_rack, laundry_room/laundry_basket]}
  thermal_underwear: {aliases: [long_johns, base_layer, thermals], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  hosiery_pack: {aliases: [tights_pack, stockings_pack], places: [bedroom/dresser, bedroom/wardrobe]}
  vest: {aliases: [waistcoat_casual, gilet, body_warmer, sleeveless_jacket], places: [bedroom/wardrobe, corridor/coat_rack, closet/wardrobe, laundry_room/laundry_basket]}
  hoodie_zip: {aliases: [zip_up_hoodie, fleece_jacket], places: [bedroom/dresser, bedroom/wardrobe, corridor/coat_rack, laundry_room/laundry_basket]}
  sari: {aliases: [kurta, salwar, kameez, dirndl, traditional_dress], places: [bedroom/wardrobe, closet/wardrobe, laundry_room/laundry_basket]}
  lingerie_set: {aliases: [nightie_set, negligee], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  maternity_clothes: {aliases: [nursing_bra, maternity_jeans], places: [bedroom/dresser, bedroom/wardrobe, laundry_room/laundry_basket]}
  rain_poncho: {aliases: [poncho, rain_cape, waterproof_trousers], places: [corridor/coat_rack, lobby/coat_rack, closet/shelf]}
  wetsuit_gear: {aliases: [dry_robe, changing_robe, surf_poncho], places: [closet/shelf, garage/garage_shelf, storage_room/shelf]}
  formal_wear: {aliases: [wedding_dress, bridesmaid_dress, prom_dress, suit_bag, garment_bag], places: [bedroom/wardrobe, closet/wardrobe]}
  clothing_accessories: {aliases: [handkerchief, handkerchiefs, pocket_square, bandana, arm_warmers, leg_warmers], places: [bedroom/dresser, bedroom/wardrobe]}
  hat_box: {aliases: [shoe_box_storage, boot_box], places: [closet/shelf, bedroom/wardrobe, storage_room/shelf]}
  clothes_brush: {aliases: [suit_brush, lint_comb], places: [bedroom/wardrobe, bedroom/dresser, closet/shelf]}
  sewing_patches: {aliases: [iron_on_transfer, name_labels, clothing_labels], places: [storage_room/shelf, home_office/shelf]}
  mending_kit: {aliases: [travel_sewing_kit, button_kit], places: [bedroom/dresser, storage_room/shelf]}
  # ===== shoes & entrance =====
  house_slippers_kids: {aliases: [kids_slippers, childrens_slippers], places: [childs_room/carpet, corridor/shoe_rack, childs_room/wardrobe]}
  shoe_bag: {aliases: [boot_bag, shoe_pouch], places: [closet/shelf, corridor/shoe_rack, bedroom/wardrobe]}
  doormat_small: {aliases: [boot_scraper], places: [lobby/carpet, corridor/carpet]}
  dog_walking_bag: {aliases: [walkies_bag, treat_pouch], places: [corridor/coat_rack, lobby/coat_rack, corridor/console_table]}
  post_tray: {aliases: [mail_tray, letter_rack, mail_organizer, incoming_mail], places: [corridor/console_table, home_office/desk, lobby/console_table]}
  parcel: {aliases: [delivery_parcel, mail_package], places: [corridor/console_table, home_office/desk, lobby/console_table]}
  car_documents: {aliases: [car_registration, vehicle_log, insurance_documents], places: [home_office/filing_cabinet, home_office/cabinet, home_office/desk]}
  # ===== kids and toys =====
  stacking_toy: {aliases: [nesting_cups, stacking_tower, pyramid_rings], places: [playroom/toy_box, childs_room/toy_box, playroom/shelf]}
  baby_toy: {aliases: [rattle, rattles, baby_rattle, activity_cube, sensory_ball, soft_blocks], places: [playroom/toy_box, childs_room/toy_box, childs_room/bed]}
  play_mat_toys: {aliases: [activity_gym, baby_gym], places: [playroom/carpet, childs_room/carpet]}
  marble_run: {aliases: [ball_run, gear_set, toy_construction], places: [playroom/shelf, playroom/toy_box, childs_room/shelf]}
  toy_robot: {aliases: [robot_toy, transformer_toy, interactive_pet, tamagotchi], places: [playroom/toy_box, childs_room/toy_box, childs_room/shelf]}
  board_book_set: {aliases: [touch_and_feel_book, bath_book, cloth_book], places: [childs_room/bookshelf, childs_room/shelf, playroom/toy_box]}
  doll_accessories: {aliases: [doll_pram, doll_stroller, doll_bed, dollhouse_furniture], places: [playroom/toy_box, childs_room/toy_box, playroom/shelf]}
  toy_vehicle_large: {aliases: [toy_garage, car_garage_toy, toy_parking_garage, toy_airport], places: [playroom/shelf, playroom/carpet, playroom/toy_box]}
  train_track: {aliases: [wooden_railway, brio_track, train_tracks], places: [playroom/toy_box, playroom/storage_box, playroom/shelf]}
  sand_pit_toys: {aliases: [sandbox_toys, water_table_toys], places: ["*/garden_storage", garage/storage_box, playroom/toy_box]}
  pool_toys: {aliases: [inflatable_pool, paddling_pool, pool_noodle, water_toys], places: ["*/garden_storage", garage/garage_shelf, storage_room/shelf]}
  swing: {aliases: [garden_swing, tire_swing, baby_swing_seat], places: ["*/garden_storage", garage/garage_shelf, storage_room/shelf]}
  trampoline_parts: {aliases: [mini_trampoline, rebounder], places: [playroom/carpet, exercise_room/carpet, garage/carpet]}
  walkie_talkie: {aliases: [walkie_talkies, two_way_radio, kids_walkie_talkie], places: [childs_room/shelf, playroom/toy_box, playroom/shelf]}
  kids_camera: {aliases: [toy_camera, kids_tablet_case], places: [childs_room/shelf, childs_room/desk]}
  school_supplies: {aliases: [homework_folder, school_books, spelling_book, reading_folder], places: [childs_room/desk, childs_room/bookshelf, home_office/desk]}
  lunch_money: {aliases: [pocket_money, allowance_jar], places: [childs_room/shelf, childs_room/dresser]}
  kids_art: {aliases: [childrens_drawings, kids_artwork, drawings], places: [childs_room/desk, kitchen/fridge, childs_room/shelf]}
  sticker_chart: {aliases: [reward_chart, chore_chart], places: [kitchen/fridge, childs_room/desk]}
  bath_seat_baby: {aliases: [baby_bath_support, bath_ring], places: [bathroom/bathtub, bathroom/bathroom_cabinet]}
  baby_gate_parts: {aliases: [stair_gate, safety_gate], places: [storage_room/shelf, garage/garage_shelf]}
  nursing_pillow: {aliases: [feeding_pillow, breastfeeding_pillow], places: [childs_room/armchair, childs_room/bed, childs_room/wardrobe]}
  baby_sling_bag: {aliases: [baby_wrap_carrier], places: [childs_room/wardrobe, corridor/coat_rack]}
  baby_nail_clipper: {aliases: [baby_grooming_kit, baby_brush, baby_thermometer], places: [childs_room/changing_table, bathroom/bathroom_cabinet]}
  bottle_drying_rack: {aliases: [bottle_drainer], places: [kitchen/dish_rack, kitchen/counter, kitchen/kitchen_cabinet]}
  formula_dispenser: {aliases: [milk_powder_dispenser], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  toddler_utensils: {aliases: [kids_cutlery, baby_spoon, baby_fork], places: [kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/dishwasher]}
  # ===== office and tech =====
  desk_lamp_office: {aliases: [], places: [home_office/desk, bedroom/nightstand, childs_room/desk]}
  cable_organizer: {aliases: [cable_management, cable_clips, cable_sleeve], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet]}
  charging_station: {aliases: [charging_dock, charging_hub], places: [home_office/desk, bedroom/nightstand, corridor/console_table]}
  phone_stand: {aliases: [tablet_stand, phone_holder_desk], places: [home_office/desk, bedroom/nightstand]}
  laptop_cooling_pad: {aliases: [laptop_riser], places: [home_office/desk, home_office/shelf]}
  spare_cables_box: {aliases: [cable_drawer_box, old_cables], places: [home_office/filing_cabinet, home_office/cabinet, storage_room/shelf, storage_room/storage_box]}
  graphics_tablet: {aliases: [drawing_tablet, stylus, stylus_pen, apple_pencil], places: [home_office/desk, home_office/shelf]}
  webcam_cover: {aliases: [privacy_screen, screen_cleaner, screen_wipes], places: [home_office/desk, home_office/filing_cabinet]}
  old_phone: {aliases: [old_phones, broken_phone, spare_phone], places: [home_office/filing_cabinet, home_office/cabinet, storage_room/storage_box]}
  smart_glasses: {aliases: [ar_glasses], places: [home_office/desk, bedroom/nightstand]}
  e_ink_notebook: {aliases: [digital_notepad], places: [home_office/desk, bedroom/nightstand]}
  fax_machine: {aliases: [desk_phone, voip_phone], places: [home_office/desk, home_office/shelf]}
  calculator_charger: {aliases: [charging_cable_kids], places: [home_office/desk]}
  portable_monitor: {aliases: [projector, mini_projector, projector_screen], places: [home_office/shelf, living_room/tv_stand, storage_room/shelf]}
  gaming_pc_parts: {aliases: [graphics_card, computer_parts, ram_sticks, motherboard, hard_disk], places: [home_office/filing_cabinet, home_office/cabinet, home_office/shelf, storage_room/shelf]}
  # ===== tools / garage / garden =====
  toolbox_portable: {aliases: [tool_bag, tool_roll, tool_case], places: [garage/tool_cabinet, garage/garage_shelf, garage/workbench, utility_room/shelf]}
  stud_wall_tools: {aliases: [drywall_saw, plaster_trowel, tile_cutter, grout_float], places: [garage/garage_shelf, garage/tool_cabinet, garage/workbench]}
  extension_reel: {aliases: [cable_reel, extension_cable_reel], places: [garage/garage_shelf, garage/tool_cabinet, utility_room/shelf]}
  workshop_vacuum: {aliases: [shop_vac, wet_dry_vacuum], places: [garage/carpet, garage/garage_shelf]}
  pressure_washer: {aliases: [jet_washer, power_washer], places: [garage/carpet, garage/garage_shelf, garden_shed/carpet]}
  wheelbarrow: {aliases: [garden_cart, garden_trolley], places: [garden_shed/carpet, garage/carpet, patio/carpet]}
  garden_kneeler: {aliases: [kneeling_pad, kneeler], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf]}
  plant_labels: {aliases: [plant_markers, plant_ties, garden_twine, plant_supports, bamboo_canes, garden_wire], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf]}
  seed_storage: {aliases: [seed_box, seed_tin, seed_organiser], places: [garden_shed/potting_bench, garden_shed/shelf, garage/garage_shelf, storage_room/shelf]}
  compost_bin_garden: {aliases: [garden_compost_bin, compost_tumbler], places: [patio/compost_bin, garden_shed/carpet]}
  garden_furniture_cover: {aliases: [furniture_cover, patio_cover], places: ["*/garden_storage", garden_shed/shelf, garage/garage_shelf]}
  outdoor_lighting: {aliases: [garden_lights, festoon_lights, patio_lights], places: ["*/garden_storage", garden_shed/shelf, garage/garage_shelf, storage_room/shelf]}
  pool_supplies: {aliases: [pool_chlorine, pool_test_kit, pool_skimmer, pool_cover, hot_tub_chemicals], places: [garden_shed/shelf, garage/garage_shelf, utility_room/shelf]}
  firewood: {aliases: [logs, log_basket, kindling, fire_logs], places: [living_room/mantelpiece, patio/garden_storage, garage/garage_shelf]}
  fireplace_tools: {aliases: [fire_poker, fire_tongs, fireguard, fire_screen, coal_scuttle], places: [living_room/mantelpiece, living_room/carpet]}
  leaf_bags: {aliases: [garden_waste_bags, garden_sacks], places: [garden_shed/shelf, garage/garage_shelf, "*/garden_storage"]}
  pest_control: {aliases: [rat_trap, slug_trap, insect_trap, ant_powder], places: [garden_shed/shelf, garage/garage_shelf, utility_room/shelf]}
  ladder_stool: {aliases: [folding_step, step_platform_ladder], places: [utility_room/carpet, "*/cleaning_cabinet", garage/carpet]}
  tarp: {aliases: [tarpaulin, ground_sheet, dust_cover], places: [garage/garage_shelf, garden_shed/shelf, storage_room/shelf]}
  bungee_cords: {aliases: [ratchet_straps, tie_down_straps, rope, bungee_cord], places: [garage/garage_shelf, garage/tool_cabinet, garden_shed/shelf]}
  painting_tape_roll: {aliases: [masking_tape_roll], places: [garage/garage_shelf, garage/tool_cabinet, utility_room/shelf]}
  car_seat_covers: {aliases: [car_cushions, boot_liner, trunk_organizer], places: [garage/garage_shelf, storage_room/shelf]}
  motorcycle_gear: {aliases: [motorbike_helmet, motorcycle_helmet, motorcycle_jacket, riding_gloves], places: [garage/garage_shelf, corridor/coat_rack, closet/shelf]}
  electric_scooter: {aliases: [e_scooter, hoverboard, segway], places: [garage/carpet, corridor/shoe_rack, corridor/carpet]}
  ev_charger_cable: {aliases: [charging_cable_car, type_2_cable], places: [garage/garage_shelf, garage/tool_cabinet]}
  # ===== pets =====
  fish_tank_accessories: {aliases: [aquarium_heater, air_pump, aquarium_decor, aquarium_plants], places: [utility_room/shelf, storage_room/shelf, living_room/shelf]}
  bird_cage_accessories: {aliases: [bird_perch, cuttlefish_bone, bird_bath_indoor], places: [utility_room/shelf, storage_room/shelf]}
  dog_clothes: {aliases: [dog_coat, dog_jumper, dog_raincoat, dog_boots], places: [corridor/coat_rack, utility_room/shelf, lobby/coat_rack]}
  pet_gate: {aliases: [dog_gate, pet_playpen, puppy_pen], places: [storage_room/shelf, garage/garage_shelf]}
  pet_stairs: {aliases: [dog_ramp, pet_steps], places: [living_room/carpet, bedroom/carpet]}
  cat_scratcher: {aliases: [scratching_post, scratching_pad, cat_tree, cat_tower], places: [living_room/carpet, utility_room/carpet]}
  pet_training: {aliases: [clicker_training, training_treats, puppy_pads, training_pads], places: [utility_room/shelf, kitchen/kitchen_cabinet, kitchen/cabinet]}
  poop_scooper: {aliases: [pooper_scooper, litter_picker], places: [garage/garage_shelf, garden_shed/shelf, utility_room/shelf]}
  pet_id: {aliases: [pet_tag, microchip_card, pet_passport, vaccination_record], places: [home_office/filing_cabinet, home_office/cabinet, corridor/console_table]}
  horse_tack: {aliases: [saddle, bridle, riding_helmet, jodhpurs], places: [garage/garage_shelf, storage_room/shelf, closet/shelf]}
  # ===== sports and exercise =====
  yoga_wheel: {aliases: [yoga_blocks_set, pilates_ring], places: [exercise_room/shelf, exercise_room/carpet]}
  gym_equipment_small: {aliases: [battle_ropes, suspension_trainer, trx, push_up_board, dip_bars], places: [exercise_room/shelf, exercise_room/weight_rack, garage/garage_shelf]}
  running_gear: {aliases: [running_belt, running_vest, hydration_vest, arm_band, armband, reflective_vest], places: [exercise_room/shelf, bedroom/dresser, closet/shelf]}
  cycling_gear: {aliases: [cycling_jersey, bib_shorts, cycling_gloves, bike_computer], places: [bedroom/dresser, exercise_room/shelf, garage/garage_shelf]}
  climbing_gear: {aliases: [chalk_bag, belay_device, quickdraws, climbing_chalk], places: [storage_room/shelf, garage/garage_shelf, closet/shelf]}
  darts: {aliases: [dartboard, dart_set, darts_case], places: [living_room/shelf, playroom/shelf, garage/garage_shelf]}
  billiards: {aliases: [pool_cue, snooker_cue, pool_balls, cue_chalk], places: [playroom/shelf, living_room/shelf, garage/garage_shelf]}
  table_tennis_set: {aliases: [ping_pong_set, ping_pong_net], places: [playroom/shelf, garage/garage_shelf, storage_room/shelf]}
  badminton_set: {aliases: [volleyball_net, croquet_set, garden_games, boules, petanque, cornhole], places: ["*/garden_storage", garage/garage_shelf, storage_room/shelf]}
  football_goal: {aliases: [pop_up_goal, goal_net], places: ["*/garden_storage", garage/garage_shelf, garage/carpet]}
  water_sports: {aliases: [paddle_board, kayak_paddle, life_jacket, buoyancy_aid, bodyboard, surfboard], places: [garage/garage_shelf, storage_room/shelf, garage/carpet]}
  ice_hockey: {aliases: [hockey_puck, hockey_skates, hockey_pads, goalie_mask], places: [garage/garage_shelf, storage_room/shelf, closet/shelf]}
  gym_mat_cleaner: {aliases: [mat_spray, equipment_wipes], places: [exercise_room/shelf, "*/cleaning_cabinet"]}
  sports_trophy_kids: {aliases: [participation_medal], places: [childs_room/shelf, living_room/shelf]}
  fitness_tracker_charger: {aliases: [watch_charger], places: [bedroom/nightstand, home_office/desk]}
  # ===== cleaning and laundry =====
  lint_roller_refill: {aliases: [sticky_roller_refill], places: ["*/cleaning_cabinet", utility_room/shelf, closet/shelf]}
  scrub_brush_floor: {aliases: [deck_brush, yard_brush, stiff_brush], places: ["*/cleaning_cabinet", garage/garage_shelf, garden_shed/shelf]}
  window_vac: {aliases: [window_vacuum, window_cleaning_kit], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf]}
  steam_cleaner: {aliases: [carpet_cleaner_machine, carpet_shampooer, upholstery_cleaner], places: ["*/cleaning_cabinet", utility_room/shelf, storage_room/shelf]}
  laundry_supplies: {aliases: [laundry_scoop, measuring_scoop, laundry_sheets, colour_catcher], places: [laundry_room/shelf, laundry_room/cabinet, utility_room/shelf]}
  drying_rack_portable: {aliases: [sock_dryer, hanging_sock_dryer, peg_hanger], places: [laundry_room/shelf, utility_room/shelf, laundry_room/dryer]}
  sewing_repairs: {aliases: [mending_basket, darning_egg], places: [storage_room/shelf, laundry_room/shelf, home_office/shelf]}
  shoe_cleaning_kit: {aliases: [sneaker_cleaner, suede_brush], places: [corridor/shoe_rack, utility_room/shelf, closet/shelf]}
  drain_cleaner: {aliases: [drain_unblocker, caustic_soda, plunger_sink, drain_snake], places: ["*/cleaning_cabinet", kitchen/kitchen_cabinet, bathroom/bathroom_cabinet, utility_room/shelf]}
  bin_cleaner: {aliases: [bin_deodoriser, bin_freshener], places: ["*/cleaning_cabinet", utility_room/shelf, kitchen/kitchen_cabinet]}
  oven_liner: {aliases: [bbq_mat, hob_protector], places: [kitchen/kitchen_cabinet, kitchen/cabinet]}
  dehumidifier_crystals: {aliases: [moisture_absorber, damp_trap], places: [utility_room/shelf, storage_room/shelf, closet/shelf]}
  moth_balls: {aliases: [moth_repellent, cedar_blocks, lavender_sachets], places: [closet/shelf, bedroom/wardrobe, bedroom/dresser]}
  laundry_net_shoes: {aliases: [shoe_wash_bag], places: [laundry_room/shelf]}
  # ===== decor and home =====
  throw_pillow_cover: {aliases: [cushion_cover, cushion_covers, pillow_cover], places: ["*/linen_cabinet", living_room/storage_box, living_room/sofa, laundry_room/laundry_basket]}
  table_runner_seasonal: {aliases: [seasonal_tablecloth, christmas_tablecloth], places: ["*/linen_cabinet", dining_room/sideboard, storage_room/storage_box]}
  decorative_plates: {aliases: [display_plate, commemorative_plate, plate_stand], places: [dining_room/sideboard, living_room/shelf, living_room/mantelpiece]}
  globe_decor: {aliases: [decorative_globe, world_globe], places: [home_office/shelf, living_room/shelf, living_room/bookshelf]}
  terrarium: {aliases: [glass_terrarium, moss_terrarium], places: [living_room/shelf, living_room/windowsill, home_office/desk]}
  hourglass: {aliases: [sand_timer, desk_toy, newtons_cradle], places: [home_office/desk, home_office/shelf, living_room/shelf]}
  wind_spinner: {aliases: [suncatcher, dreamcatcher, mobile_hanging], places: [living_room/windowsill, living_room/shelf, childs_room/shelf]}
  door_wreath: {aliases: [front_door_wreath, seasonal_wreath], places: [storage_room/storage_box, storage_room/shelf]}
  cushion_insert: {aliases: [pillow_insert, cushion_pad], places: ["*/linen_cabinet", storage_room/storage_box, closet/shelf]}
  rug_pad: {aliases: [rug_gripper, rug_underlay], places: [storage_room/shelf, storage_room/storage_box]}
  doorstop_decor: {aliases: [draught_excluder, draft_stopper], places: [corridor/carpet, storage_room/shelf]}
  photo_prints: {aliases: [loose_photos, polaroids, photo_negatives], places: [living_room/bookshelf, storage_room/storage_box, home_office/filing_cabinet]}
  artwork_kids_frame: {aliases: [art_display_frame], places: [living_room/shelf, childs_room/shelf]}
  light_fixture_spare: {aliases: [lampshade_spare, ceiling_light_fitting], places: [storage_room/shelf, utility_room/shelf]}
  frame_hanging_kit: {aliases: [picture_hanging_kit, command_strips, adhesive_hooks], places: [garage/tool_cabinet, utility_room/shelf, home_office/filing_cabinet]}
  wallpaper_roll: {aliases: [wallpaper, wallpaper_paste], places: [storage_room/shelf, garage/garage_shelf]}
  tile_samples: {aliases: [paint_samples, swatches, fabric_swatches], places: [storage_room/shelf, home_office/shelf]}
  # ===== medicine and care =====
  allergy_kit: {aliases: [allergy_tablets, hay_fever_tablets, antihistamine_cream], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  sleep_medicine: {aliases: [melatonin, sleeping_pills, sleep_tablets], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/nightstand]}
  cold_sore_cream: {aliases: [lip_cream_medical], places: [bathroom/bathroom_cabinet, bathroom/cabinet]}
  muscle_rub: {aliases: [deep_heat, heat_rub, tiger_balm, muscle_gel], places: [bathroom/bathroom_cabinet, bathroom/cabinet, exercise_room/shelf]}
  wound_care: {aliases: [steri_strips, wound_dressing, burn_gel], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  medical_device: {aliases: [tens_machine, nebuliser, cpap_machine, cpap_mask], places: [bedroom/nightstand, bathroom/bathroom_cabinet, storage_room/shelf]}
  hearing_aid: {aliases: [hearing_aids, hearing_aid_batteries, hearing_aid_case], places: [bedroom/nightstand, bathroom/bathroom_cabinet]}
  mobility_aid: {aliases: [rollator, walking_frame, shower_chair, grab_rail], places: [corridor/carpet, bathroom/carpet, storage_room/shelf]}
  pill_cutter: {aliases: [pill_crusher, pill_splitter], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  syringes: {aliases: [oral_syringe, medicine_spoon, medicine_cup, dosing_cup], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  pregnancy_supplies: {aliases: [ovulation_tests, prenatal_vitamins], places: [bathroom/bathroom_cabinet, bathroom/cabinet, bedroom/nightstand]}
  first_aid_refills: {aliases: [bandage_refill, plaster_refill], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  ice_pack_reusable: {aliases: [hot_cold_pack, gel_ice_pack], places: [kitchen/freezer, "*/freezer", bathroom/bathroom_cabinet]}
  orthotic: {aliases: [knee_brace, wrist_brace, ankle_support, back_brace, posture_corrector, splint], places: [bathroom/bathroom_cabinet, bedroom/wardrobe, bedroom/dresser, storage_room/shelf]}
  glasses_repair_kit: {aliases: [lens_cleaner, lens_cloth], places: [bedroom/nightstand, home_office/desk, bedroom/dresser]}
  # ===== more everyday things =====
  bread_crumbs_fresh: {aliases: [fresh_breadcrumbs], places: [kitchen/freezer, "*/freezer", kitchen/fridge]}
  hot_dog_buns: {aliases: [burger_buns, brioche_buns, slider_buns], places: [kitchen/bread_bin, kitchen/counter, kitchen/kitchen_cabinet, kitchen/freezer]}
  wraps_pack: {aliases: [flatbread, flatbreads, lavash, chapati, roti], places: [kitchen/bread_bin, kitchen/kitchen_cabinet, kitchen/cabinet, kitchen/counter]}
  sauerkraut_jar: {aliases: [fermented_vegetables], places: [kitchen/fridge]}
  pasta_fresh_sauce: {aliases: [carbonara_sauce, alfredo_sauce], places: [kitchen/fridge]}
  oat_bar: {aliases: [oat_bars, breakfast_bar], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  rice_noodles: {aliases: [glass_noodles, udon, soba, vermicelli], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  tortellini: {aliases: [fresh_tortellini, filled_pasta], places: [kitchen/fridge, kitchen/freezer]}
  dumpling_wrappers: {aliases: [wonton_wrappers, spring_roll_wrappers, filo_pastry, phyllo], places: [kitchen/fridge, kitchen/freezer]}
  nut_milk: {aliases: [cashew_milk, hazelnut_milk, rice_milk, coconut_drink], places: [kitchen/fridge, pantry_room/shelf]}
  sparkling_juice: {aliases: [fizzy_juice, elderflower_presse], places: [kitchen/fridge, pantry_room/shelf]}
  canned_cocktail: {aliases: [hard_seltzer, alcopop, premixed_drink], places: [kitchen/fridge, pantry_room/shelf]}
  non_alcoholic_beer: {aliases: [alcohol_free_beer, zero_beer], places: [kitchen/fridge, pantry_room/shelf]}
  water_jug_fridge: {aliases: [fridge_water_bottle, glass_water_bottle], places: [kitchen/fridge, kitchen/kitchen_cabinet, kitchen/cabinet]}
  ice_cream_toppings: {aliases: [sprinkle_jar, waffle_sauce, ice_cream_sauce], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  dessert_mix: {aliases: [mousse_mix, instant_pudding, cheesecake_mix, pudding_box, pudding_mix, jello_box], places: [kitchen/kitchen_cabinet, kitchen/cabinet, pantry_room/shelf]}
  sports_nutrition: {aliases: [energy_gels, electrolyte_tablets, bcaa, creatine, pre_workout], places: [kitchen/kitchen_cabinet, kitchen/cabinet, exercise_room/shelf]}
  herbal_remedy: {aliases: [herbal_tea_medicinal, echinacea, arnica_cream, tea_tree_oil], places: [bathroom/bathroom_cabinet, bathroom/cabinet, kitchen/kitchen_cabinet]}
  phone_accessories: {aliases: [pop_socket, phone_grip, phone_ring, screen_protector, phone_lanyard], places: [home_office/desk, bedroom/nightstand, bedroom/dresser]}
  smart_speaker_accessories: {aliases: [speaker_stand, speaker_mount], places: [living_room/shelf, living_room/tv_stand]}
  tv_wall_mount_spare: {aliases: [tv_legs, tv_feet], places: [storage_room/storage_box, storage_room/shelf]}
  game_storage: {aliases: [game_case_holder, cartridge_case, controller_stand], places: [living_room/tv_stand, television_room/tv_stand, playroom/shelf]}
  vr_accessories: {aliases: [vr_controllers, vr_charging_dock], places: [living_room/tv_stand, home_office/shelf, home_office/desk]}
  kindle_case: {aliases: [e_reader_cover], places: [bedroom/nightstand, home_office/desk]}
  electric_toothbrush_charger: {aliases: [toothbrush_charger, shaver_charger], places: [bathroom/shelf, bathroom/bathroom_cabinet, bathroom/sink]}
  camera_film: {aliases: [film_roll, film_canister], places: [home_office/shelf, home_office/filing_cabinet]}
  memory_card_case: {aliases: [sd_card_holder], places: [home_office/desk, home_office/filing_cabinet]}
  walkman: {aliases: [mp3_player, ipod, portable_cd_player], places: [bedroom/nightstand, home_office/desk, living_room/shelf]}
  keyboard_instrument_accessories: {aliases: [sustain_pedal, piano_stool_cushion], places: [living_room/piano, living_room/instrument_stand]}
  music_stand_portable: {aliases: [folding_music_stand], places: [living_room/instrument_stand, storage_room/shelf]}
  sewing_thread_box: {aliases: [thread_box, bobbin_box], places: [home_office/shelf, storage_room/shelf, "*/craft_table"]}
  craft_tools: {aliases: [craft_punch, cutting_blade, scoring_tool, bone_folder], places: ["*/craft_table", home_office/shelf, storage_room/shelf]}
  glue_sticks_refill: {aliases: [glue_gun_sticks], places: ["*/craft_table", home_office/shelf, utility_room/shelf]}
  easel_kids: {aliases: [art_easel, chalkboard_easel], places: [playroom/carpet, childs_room/carpet, playroom/shelf]}
  pen_refills: {aliases: [ink_refills, pen_ink, fountain_pen_ink], places: [home_office/desk, home_office/filing_cabinet, home_office/cabinet]}
  desk_mat: {aliases: [desk_pad, blotter], places: [home_office/desk, home_office/shelf]}
  bookmark: {aliases: [bookmarks, book_light, reading_light_clip], places: [bedroom/nightstand, living_room/bookshelf, home_office/desk]}
  library_card: {aliases: [membership_card], places: [corridor/console_table, home_office/desk, bedroom/nightstand]}
  religious_items: {aliases: [rosary, prayer_beads, prayer_mat, menorah], places: [living_room/shelf, bedroom/nightstand, bedroom/dresser]}

# Commonsense DEVELOPMENT set for tidyscene.
#
# What it is: a small development set used to choose how much the household
# knowledge table leads the learned prior (e.g. the blending weight between
# the two).  For each everyday object it lists the places where a tidy person
# would put it away in one concrete house; a ranking is judged by whether its
# top-1 receptacle is one of these places.
#
# It was written independently of the evaluation check set
# (commonsense_check.yaml) and of the knowledge table
# (household_knowledge.yaml), from general commonsense only, by the tidyscene
# developers.  Neither of those files was consulted while writing it.  It must
# not be used for final evaluation.
#
# Format:
#   houses[].rooms:   room -> receptacle categories (snake_case, as scene
#                     graphs spell them; spellings vary between houses on
#                     purpose)
#   houses[].objects: object category (snake_case) -> acceptable
#                     "room/receptacle" places in THAT house (1-3 each)
#
# License: MIT (c) the tidyscene developers.

houses:
  - name: family_house
    rooms:
      kitchen: [refrigerator, freezer, countertop, cupboard, kitchen_drawer, sink, oven, dishwasher, kitchen_table, spice_rack]
      dining_room: [dining_table, sideboard, china_cabinet]
      living_room: [couch, coffee_table, tv_stand, bookcase, side_table]
      bedroom: [bed, nightstand, dresser, wardrobe, vanity_table]
      childs_room: [bed, toy_box, bookshelf, desk, wardrobe]
      bathroom: [bathtub, shower, toilet, medicine_cabinet, towel_rack, sink_cabinet]
      garage: [workbench, tool_cabinet, storage_shelf, bike_rack]
      laundry_room: [washing_machine, dryer, laundry_basket, utility_shelf]
      hallway: [shoe_rack, coat_rack]
    objects:
      # food & drink
      oat_milk: [kitchen/refrigerator]
      greek_yogurt: [kitchen/refrigerator]
      cheddar_cheese_block: [kitchen/refrigerator]
      bottle_of_orange_juice: [kitchen/refrigerator]
      frozen_peas: [kitchen/freezer]
      ice_cream_tub: [kitchen/freezer]
      box_of_cereal: [kitchen/cupboard]
      pasta_packet: [kitchen/cupboard]
      ground_cinnamon: [kitchen/spice_rack, kitchen/cupboard]
      can_of_soda: [kitchen/refrigerator, kitchen/cupboard]
      loaf_of_bread: [kitchen/countertop, kitchen/cupboard]
      bunch_of_bananas: [kitchen/countertop, kitchen/kitchen_table]
      dog_food_bag: [kitchen/cupboard, garage/storage_shelf]
      # kitchenware & dining
      dish_sponge: [kitchen/sink]
      dinner_plates: [kitchen/cupboard, dining_room/china_cabinet]
      wine_glasses: [dining_room/china_cabinet, kitchen/cupboard]
      silver_forks: [kitchen/kitchen_drawer, dining_room/sideboard]
      frying_pan: [kitchen/cupboard]
      baking_tray: [kitchen/oven, kitchen/cupboard]
      toaster: [kitchen/countertop]
      dirty_coffee_cup: [kitchen/dishwasher, kitchen/sink]
      cloth_napkins: [dining_room/sideboard]
      candlesticks: [dining_room/dining_table, dining_room/sideboard]
      # living room
      tv_remote: [living_room/coffee_table, living_room/tv_stand]
      throw_blanket: [living_room/couch]
      board_game: [living_room/bookcase]
      photo_album: [living_room/bookcase]
      hardcover_novel: [living_room/bookcase, bedroom/nightstand]
      game_console_controller: [living_room/tv_stand]
      scented_candle: [living_room/side_table, living_room/coffee_table]
      # bedroom & clothing
      reading_glasses: [bedroom/nightstand]
      alarm_clock: [bedroom/nightstand]
      silk_pajamas: [bedroom/dresser]
      wool_sweater: [bedroom/wardrobe, bedroom/dresser]
      business_suit: [bedroom/wardrobe]
      perfume_bottle: [bedroom/vanity_table]
      jewelry_box: [bedroom/vanity_table, bedroom/dresser]
      spare_pillowcases: [bedroom/wardrobe]
      winter_coat: [hallway/coat_rack, bedroom/wardrobe]
      umbrella: [hallway/coat_rack]
      rain_boots: [hallway/shoe_rack]
      running_shoes: [hallway/shoe_rack]
      dog_leash: [hallway/coat_rack]
      # child's room & toys
      stuffed_teddy_bear: [childs_room/toy_box, childs_room/bed]
      lego_bricks: [childs_room/toy_box]
      toy_dinosaur: [childs_room/toy_box]
      picture_book: [childs_room/bookshelf]
      crayons_box: [childs_room/desk]
      school_backpack: [childs_room/desk]
      # bathroom, toiletries & medicine
      toothpaste_tube: [bathroom/medicine_cabinet, bathroom/sink_cabinet]
      shampoo_bottle: [bathroom/shower, bathroom/bathtub]
      bath_towel: [bathroom/towel_rack]
      toilet_brush: [bathroom/toilet]
      toilet_paper_rolls: [bathroom/sink_cabinet]
      ibuprofen_tablets: [bathroom/medicine_cabinet]
      adhesive_bandages: [bathroom/medicine_cabinet]
      rubber_duck: [bathroom/bathtub, childs_room/toy_box]
      # garage, tools & sports
      screwdriver_set: [garage/tool_cabinet, garage/workbench]
      cordless_drill: [garage/tool_cabinet, garage/workbench]
      tape_measure: [garage/tool_cabinet]
      motor_oil: [garage/storage_shelf]
      bicycle_helmet: [garage/bike_rack, garage/storage_shelf]
      garden_gloves: [garage/storage_shelf]
      # laundry
      laundry_detergent: [laundry_room/utility_shelf]
      fabric_softener: [laundry_room/utility_shelf]
      stain_remover_spray: [laundry_room/utility_shelf]
      dryer_sheets: [laundry_room/utility_shelf]
      dirty_socks: [laundry_room/laundry_basket]

  - name: small_apartment
    rooms:
      kitchen: [fridge, counter, top_cabinet, bottom_cabinet, sink, stove, microwave, cutlery_drawer]
      living_room: [sofa, armchair, coffee_table, tv_stand, bookshelf]
      bedroom: [bed, bedside_table, chest_of_drawers, closet, laundry_hamper]
      bathroom: [bathtub, toilet, vanity_sink, bathroom_cabinet, towel_hook, washing_machine]
      home_office: [desk, office_chair, filing_cabinet, shelf, printer_stand]
    objects:
      # food & drink
      almond_milk_carton: [kitchen/fridge]
      stick_of_butter: [kitchen/fridge]
      carton_of_eggs: [kitchen/fridge]
      leftovers_container: [kitchen/fridge]
      frozen_dumplings: [kitchen/fridge]
      sparkling_water_bottles: [kitchen/fridge]
      jar_of_peanut_butter: [kitchen/top_cabinet]
      bag_of_rice: [kitchen/top_cabinet, kitchen/bottom_cabinet]
      instant_noodles: [kitchen/top_cabinet]
      olive_oil_bottle: [kitchen/counter, kitchen/top_cabinet]
      coffee_beans: [kitchen/top_cabinet, kitchen/counter]
      tea_bags: [kitchen/top_cabinet]
      cat_food_tins: [kitchen/bottom_cabinet, kitchen/top_cabinet]
      # kitchenware & cleaning
      kettle: [kitchen/counter]
      saucepan: [kitchen/bottom_cabinet, kitchen/stove]
      chopping_board: [kitchen/counter, kitchen/bottom_cabinet]
      coffee_mugs: [kitchen/top_cabinet]
      steak_knives: [kitchen/cutlery_drawer]
      wooden_spoon: [kitchen/cutlery_drawer, kitchen/counter]
      oven_mitts: [kitchen/cutlery_drawer]
      dish_soap: [kitchen/sink]
      trash_bags: [kitchen/bottom_cabinet]
      # living room, media & decor
      throw_pillows: [living_room/sofa, living_room/armchair]
      soundbar_remote: [living_room/tv_stand, living_room/coffee_table]
      hdmi_cable: [living_room/tv_stand]
      dvd_box_set: [living_room/tv_stand, living_room/bookshelf]
      vinyl_records: [living_room/bookshelf]
      paperback_thriller: [living_room/bookshelf, bedroom/bedside_table]
      jigsaw_puzzle: [living_room/bookshelf]
      potted_succulent: [living_room/bookshelf, living_room/coffee_table]
      drink_coasters: [living_room/coffee_table]
      # bedroom & clothing
      phone_charger: [bedroom/bedside_table, home_office/desk]
      sleep_mask: [bedroom/bedside_table]
      hand_cream: [bedroom/bedside_table, bathroom/bathroom_cabinet]
      folded_t_shirts: [bedroom/chest_of_drawers]
      denim_jeans: [bedroom/chest_of_drawers, bedroom/closet]
      dress_shirt: [bedroom/closet]
      winter_gloves: [bedroom/chest_of_drawers, bedroom/closet]
      leather_belt: [bedroom/closet, bedroom/chest_of_drawers]
      high_heels: [bedroom/closet]
      spare_duvet_cover: [bedroom/closet]
      worn_gym_clothes: [bedroom/laundry_hamper]
      yoga_mat: [bedroom/closet]
      tennis_racket: [bedroom/closet]
      # bathroom, toiletries, medicine & laundry
      electric_toothbrush: [bathroom/vanity_sink, bathroom/bathroom_cabinet]
      disposable_razor: [bathroom/bathroom_cabinet]
      nail_polish: [bathroom/bathroom_cabinet]
      cough_syrup: [bathroom/bathroom_cabinet]
      hair_dryer: [bathroom/bathroom_cabinet]
      hand_towel: [bathroom/towel_hook]
      bath_bombs: [bathroom/bathtub, bathroom/bathroom_cabinet]
      toilet_cleaner: [bathroom/bathroom_cabinet]
      laundry_pods: [bathroom/washing_machine, bathroom/bathroom_cabinet]
      # office & electronics
      printer_paper: [home_office/printer_stand, home_office/shelf]
      ink_cartridges: [home_office/printer_stand]
      stapler: [home_office/desk]
      ballpoint_pens: [home_office/desk]
      sticky_notes: [home_office/desk]
      tax_documents: [home_office/filing_cabinet]
      laptop: [home_office/desk]
      wireless_mouse: [home_office/desk]
      external_hard_drive: [home_office/desk, home_office/shelf]
      binders_of_receipts: [home_office/shelf, home_office/filing_cabinet]

  - name: country_house
    rooms:
      kitchen: [fridge, kitchen_counter, kitchen_island, kitchen_cabinet, kitchen_sink, dishwasher, wine_rack]
      pantry_room: [pantry_shelf, chest_freezer, storage_bin]
      utility_room: [washer, tumble_dryer, ironing_board, cleaning_cupboard, laundry_basket]
      playroom: [toy_chest, toy_shelf, craft_table, bean_bag]
      television_room: [sofa, ottoman, tv_cabinet, media_shelf]
      closet: [hanging_rail, shoe_rack, shelf, drawer_unit]
      exercise_room: [weight_rack, storage_cubby, wall_hooks]
      master_bedroom: [bed, bedside_table, dresser, vanity]
      ensuite_bathroom: [shower, toilet, bathroom_vanity, mirror_cabinet, towel_rail]
      study: [writing_desk, bookcase, drawer_cabinet]
      shed: [workbench, tool_rack, potting_bench]
    objects:
      # food & drink
      sliced_ham: [kitchen/fridge]
      bag_of_spinach: [kitchen/fridge]
      cans_of_lager: [kitchen/fridge, pantry_room/pantry_shelf]
      bottle_of_red_wine: [kitchen/wine_rack]
      frozen_fish_fillets: [pantry_room/chest_freezer]
      frozen_pizza: [pantry_room/chest_freezer]
      canned_tomatoes: [pantry_room/pantry_shelf]
      flour_bag: [pantry_room/pantry_shelf, kitchen/kitchen_cabinet]
      sack_of_potatoes: [pantry_room/storage_bin, pantry_room/pantry_shelf]
      honey_jar: [pantry_room/pantry_shelf, kitchen/kitchen_cabinet]
      red_apples: [kitchen/kitchen_counter, kitchen/kitchen_island, kitchen/fridge]
      dry_dog_kibble: [pantry_room/storage_bin]
      birthday_candles: [kitchen/kitchen_cabinet, pantry_room/pantry_shelf]
      # kitchenware
      breakfast_bowls: [kitchen/kitchen_cabinet]
      used_cereal_bowl: [kitchen/dishwasher, kitchen/kitchen_sink]
      blender: [kitchen/kitchen_counter]
      scouring_pad: [kitchen/kitchen_sink]
      baby_bottle: [kitchen/kitchen_cabinet, kitchen/kitchen_counter]
      # cleaning & laundry
      floor_mop: [utility_room/cleaning_cupboard]
      vacuum_cleaner: [utility_room/cleaning_cupboard]
      glass_cleaner_spray: [utility_room/cleaning_cupboard]
      clothes_iron: [utility_room/ironing_board, utility_room/cleaning_cupboard]
      washing_powder: [utility_room/cleaning_cupboard, utility_room/washer]
      dirty_bed_sheets: [utility_room/laundry_basket, utility_room/washer]
      cat_litter_bag: [utility_room/cleaning_cupboard]
      # playroom
      toy_train_set: [playroom/toy_chest, playroom/toy_shelf]
      building_blocks: [playroom/toy_chest]
      plush_unicorn: [playroom/toy_chest, playroom/bean_bag]
      fashion_doll: [playroom/toy_chest, playroom/toy_shelf]
      kids_storybook: [playroom/toy_shelf]
      coloring_markers: [playroom/craft_table]
      play_dough: [playroom/craft_table, playroom/toy_shelf]
      # television room
      blu_ray_discs: [television_room/media_shelf, television_room/tv_cabinet]
      universal_remote: [television_room/tv_cabinet, television_room/ottoman]
      video_game_cartridges: [television_room/tv_cabinet, television_room/media_shelf]
      fleece_blanket: [television_room/sofa, television_room/ottoman]
      wireless_headphones: [television_room/tv_cabinet, study/writing_desk]
      # closet & clothing
      winter_parka: [closet/hanging_rail]
      evening_dress: [closet/hanging_rail]
      canvas_sneakers: [closet/shoe_rack]
      leather_boots: [closet/shoe_rack]
      silk_scarf: [closet/drawer_unit, closet/shelf]
      boxer_shorts: [closet/drawer_unit, master_bedroom/dresser]
      neckties: [closet/drawer_unit, closet/hanging_rail]
      cashmere_cardigan: [closet/shelf, master_bedroom/dresser]
      # exercise & sports
      dumbbells: [exercise_room/weight_rack]
      resistance_bands: [exercise_room/storage_cubby, exercise_room/wall_hooks]
      jump_rope: [exercise_room/wall_hooks, exercise_room/storage_cubby]
      foam_roller: [exercise_room/storage_cubby]
      boxing_gloves: [exercise_room/wall_hooks, exercise_room/storage_cubby]
      soccer_ball: [exercise_room/storage_cubby, playroom/toy_chest]
      # bedroom
      earplugs: [master_bedroom/bedside_table]
      e_reader: [master_bedroom/bedside_table]
      makeup_brushes: [master_bedroom/vanity]
      wristwatch: [master_bedroom/dresser, master_bedroom/bedside_table, master_bedroom/vanity]
      # bathroom, toiletries & medicine
      body_wash: [ensuite_bathroom/shower]
      dental_floss: [ensuite_bathroom/mirror_cabinet, ensuite_bathroom/bathroom_vanity]
      contact_lens_solution: [ensuite_bathroom/mirror_cabinet]
      prescription_pills: [ensuite_bathroom/mirror_cabinet]
      bath_sheet: [ensuite_bathroom/towel_rail]
      spare_toilet_roll: [ensuite_bathroom/bathroom_vanity]
      # study, office & books
      world_atlas: [study/bookcase]
      fountain_pen: [study/writing_desk, study/drawer_cabinet]
      paper_clips: [study/drawer_cabinet, study/writing_desk]
      passport: [study/drawer_cabinet]
      # shed, tools & garden
      hedge_trimmer: [shed/tool_rack]
      claw_hammer: [shed/tool_rack, shed/workbench]
      wd_40_can: [shed/workbench, shed/tool_rack]
      terracotta_flower_pots: [shed/potting_bench]
      bag_of_potting_soil: [shed/potting_bench]

# Naming check set, ReplicaCAD + YCB (Habitat 2.0 rearrangement names), HSSD where ReplicaCAD
# has no such furniture. HELD OUT: reported before and after a change of the name matching,
# never used to choose one.
#
# What it is: one Habitat-style apartment (kitchen, living_room, bedroom, bathroom, garage: no
# dining room, home office, hallway, laundry room or child's room; the only desk is the
# bedroom's monitor stand, the washer stands in the garage), its furniture spelled as
# ReplicaCAD's assets are (frl_apartment_* with instance numbers, the URDF names
# kitchen_counter, kitchenCupboard_01, chestOfDrawers_01), the furniture ReplicaCAD lacks as
# HSSD's OVMM categories (bed, wardrobe, stand, hamper, sink, shelves, washer_dryer), and its
# objects as YCB's numbered names and ReplicaCAD's object assets. For each object, the places
# where a tidy person would put it away in THIS house.
#
# How it was written: by the tidyscene developers from general household commonsense, before
# any judge was run on it; names from the public lists in prior/data/vocabularies/
# (replicacad.yaml, hssd.yaml), places from commonsense only, nothing from any benchmark's
# annotations, object lists or votes.
#
# License: MIT (c) the tidyscene developers.
house:
  kitchen: [kitchen_counter, fridge, kitchenCupboard_01, frl_apartment_wall_cabinet_01, cabinet, sink, frl_apartment_bin_01, frl_apartment_table_01]
  living_room: [frl_apartment_sofa, frl_apartment_tvstand, frl_apartment_table_02, frl_apartment_rack_01, frl_apartment_basket, frl_apartment_bin_02]
  bedroom: [bed, chestOfDrawers_01, stand, wardrobe, frl_apartment_monitor_stand, frl_apartment_chair_01, hamper]
  bathroom: [toilet, sink, bathtub, frl_apartment_wall_cabinet_02, frl_apartment_bin_03]
  garage: [shelves, washer_dryer, frl_apartment_rack_02]
objects:
  002_master_chef_can: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01, kitchen/kitchen_counter]
  003_cracker_box: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  004_sugar_box: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01, kitchen/kitchen_counter]
  005_tomato_soup_can: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  006_mustard_bottle: [kitchen/fridge, kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  007_tuna_fish_can: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  008_pudding_box: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01, kitchen/fridge]
  010_potted_meat_can: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  011_banana: [kitchen/kitchen_counter, kitchen/frl_apartment_table_01]
  012_strawberry: [kitchen/fridge]
  013_apple: [kitchen/kitchen_counter, kitchen/fridge, kitchen/frl_apartment_table_01]
  014_lemon: [kitchen/fridge, kitchen/kitchen_counter]
  015_peach: [kitchen/kitchen_counter, kitchen/fridge, kitchen/frl_apartment_table_01]
  016_pear: [kitchen/kitchen_counter, kitchen/fridge, kitchen/frl_apartment_table_01]
  017_orange: [kitchen/kitchen_counter, kitchen/fridge, kitchen/frl_apartment_table_01]
  018_plum: [kitchen/fridge, kitchen/kitchen_counter, kitchen/frl_apartment_table_01]
  019_pitcher_base: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01, kitchen/kitchen_counter]
  021_bleach_cleanser: [kitchen/cabinet, kitchen/kitchenCupboard_01, bathroom/frl_apartment_wall_cabinet_02, garage/shelves]
  024_bowl: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  025_mug: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  026_sponge: [kitchen/sink, kitchen/kitchen_counter]
  029_plate: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  030_fork: [kitchen/cabinet, kitchen/kitchenCupboard_01]
  031_spoon: [kitchen/cabinet, kitchen/kitchenCupboard_01]
  032_knife: [kitchen/cabinet, kitchen/kitchenCupboard_01, kitchen/kitchen_counter]
  033_spatula: [kitchen/cabinet, kitchen/kitchenCupboard_01, kitchen/kitchen_counter]
  035_power_drill: [garage/shelves, garage/frl_apartment_rack_02]
  037_scissors: [bedroom/frl_apartment_monitor_stand, kitchen/cabinet, bedroom/chestOfDrawers_01]
  040_large_marker: [bedroom/frl_apartment_monitor_stand]
  042_adjustable_wrench: [garage/shelves, garage/frl_apartment_rack_02]
  043_phillips_screwdriver: [garage/shelves, garage/frl_apartment_rack_02]
  048_hammer: [garage/shelves, garage/frl_apartment_rack_02]
  053_mini_soccer_ball: [garage/shelves, garage/frl_apartment_rack_02, living_room/frl_apartment_basket]
  056_tennis_ball: [garage/shelves, garage/frl_apartment_rack_02, living_room/frl_apartment_basket]
  058_golf_ball: [garage/shelves, garage/frl_apartment_rack_02]
  062_dice: [living_room/frl_apartment_rack_01, living_room/frl_apartment_tvstand, living_room/frl_apartment_basket]
  072-a_toy_airplane: [living_room/frl_apartment_basket, living_room/frl_apartment_rack_01, bedroom/chestOfDrawers_01]
  073-a_lego_duplo: [living_room/frl_apartment_basket, living_room/frl_apartment_rack_01]
  077_rubiks_cube: [living_room/frl_apartment_rack_01, living_room/frl_apartment_basket, bedroom/frl_apartment_monitor_stand]
  frl_apartment_book_01: [living_room/frl_apartment_rack_01, bedroom/stand, living_room/frl_apartment_table_02, bedroom/frl_apartment_monitor_stand]
  frl_apartment_bowl_01: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  frl_apartment_cup_01: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  frl_apartment_plate_01: [kitchen/kitchenCupboard_01, kitchen/frl_apartment_wall_cabinet_01]
  frl_apartment_pan_01: [kitchen/kitchenCupboard_01, kitchen/cabinet]
  frl_apartment_choppingboard_02: [kitchen/kitchen_counter, kitchen/kitchenCupboard_01, kitchen/cabinet]
  frl_apartment_cushion_01: [living_room/frl_apartment_sofa, bedroom/bed]
  frl_apartment_vase_01: [living_room/frl_apartment_table_02, living_room/frl_apartment_tvstand, living_room/frl_apartment_rack_01, kitchen/frl_apartment_table_01, bedroom/chestOfDrawers_01]
  frl_apartment_remote-control_01: [living_room/frl_apartment_table_02, living_room/frl_apartment_tvstand, living_room/frl_apartment_sofa]
  frl_apartment_clock: [bedroom/stand, bedroom/chestOfDrawers_01, living_room/frl_apartment_rack_01, living_room/frl_apartment_tvstand]
  frl_apartment_umbrella: [bedroom/wardrobe, garage/shelves, garage/frl_apartment_rack_02]
  frl_apartment_shoe_01: [bedroom/wardrobe, garage/shelves, garage/frl_apartment_rack_02]
  frl_apartment_handbag: [bedroom/wardrobe, bedroom/chestOfDrawers_01]
  frl_apartment_clothes_hanger_01: [bedroom/wardrobe]
  frl_apartment_camera_02: [bedroom/chestOfDrawers_01, bedroom/stand, bedroom/frl_apartment_monitor_stand, living_room/frl_apartment_rack_01, living_room/frl_apartment_tvstand]
  frl_apartment_towel: [bathroom/frl_apartment_wall_cabinet_02, bathroom/bathtub, bedroom/wardrobe]
  soap_dispenser: [bathroom/sink, kitchen/sink]
  hand_towel: [bathroom/sink, bathroom/frl_apartment_wall_cabinet_02]
  spectacles: [bedroom/stand, bedroom/chestOfDrawers_01, bedroom/frl_apartment_monitor_stand]
  laptop: [bedroom/frl_apartment_monitor_stand, living_room/frl_apartment_table_02]
  pen: [bedroom/frl_apartment_monitor_stand]

# ReplicaCAD furniture and object names, and the YCB objects its rearrangement tasks place.
# Sources: ReplicaCAD v1.5 asset names (configs/objects: frl_apartment_*, one per asset family,
# instance numbers kept as published; urdf: chestOfDrawers, kitchen_counter, fridge,
# kitchenCupboard, cabinet), Szot et al. 2021 "Habitat 2.0", https://huggingface.co/datasets/
# ai-habitat/ReplicaCAD_dataset, CC BY 4.0; YCB object set names as habitat-lab's rearrange
# configs use them (e.g. 002_master_chef_can), Calli et al. 2015, CC BY 4.0.
# Licence of this file: MIT (tidyscene); the names are the upstream list's, credited above.
#
# `names` is the list as published (coverage in docs/names.md); `objects` / `receptacles` map
# the names the table's own spellings miss to its kinds (places come from the table only).
vocabulary: ReplicaCAD + YCB
convention: snake_case with dataset prefix and numbers
objects:
  009_gelatin_box: pudding
  019_pitcher_base: pitcher
  021_bleach_cleanser: toilet_cleaner
  040_large_marker: marker
  044_flat_screwdriver: screwdriver
  050_medium_clamp: chisel
  051_large_clamp: chisel
  052_extra_large_clamp: chisel
  053_mini_soccer_ball: sports_ball
  055_baseball: baseball_bat
  073-a_lego_duplo: lego
  frl_apartment_kitchen_utensil_01: spatula
  frl_apartment_setupbox: game_console
  frl_apartment_small_appliance_01: toaster
  frl_apartment_sponge_dish: sponge
  frl_apartment_tv_object: tablet
receptacles:
  frl_apartment_tvstand: tv_stand
  chestOfDrawers_01: dresser
  frl_apartment_rack_01: shelf
  frl_apartment_wall_cabinet_01: cabinet
  frl_apartment_monitor_stand: desk
names:
- frl_apartment_basket
- frl_apartment_beanbag
- frl_apartment_bike_01
- frl_apartment_bin_01
- frl_apartment_book_01
- frl_apartment_bowl_01
- frl_apartment_box
- frl_apartment_cabinet
- frl_apartment_camera_02
- frl_apartment_clock
- frl_apartment_clothes_hanger_01
- frl_apartment_cloth_01
- frl_apartment_cup_01
- frl_apartment_cushion_01
- frl_apartment_handbag
- frl_apartment_chair_01
- frl_apartment_choppingboard_02
- frl_apartment_indoor_plant_01
- frl_apartment_kitchen_utensil_01
- frl_apartment_knifeblock
- frl_apartment_lamp_01
- frl_apartment_mat
- frl_apartment_monitor
- frl_apartment_monitor_stand
- frl_apartment_pan_01
- frl_apartment_picture_01
- frl_apartment_plate_01
- frl_apartment_rack_01
- frl_apartment_refrigerator
- frl_apartment_remote-control_01
- frl_apartment_rug_01
- frl_apartment_setupbox
- frl_apartment_shoebox_01
- frl_apartment_shoe_01
- frl_apartment_small_appliance_01
- frl_apartment_sofa
- frl_apartment_sponge_dish
- frl_apartment_stool_02
- frl_apartment_table_01
- frl_apartment_towel
- frl_apartment_tv_object
- frl_apartment_tv_screen
- frl_apartment_tvstand
- frl_apartment_umbrella
- frl_apartment_vase_01
- frl_apartment_wall_cabinet_01
- chestOfDrawers_01
- kitchen_counter
- fridge
- kitchenCupboard_01
- cabinet
- 002_master_chef_can
- 003_cracker_box
- 004_sugar_box
- 005_tomato_soup_can
- 006_mustard_bottle
- 007_tuna_fish_can
- 008_pudding_box
- 009_gelatin_box
- 010_potted_meat_can
- 011_banana
- 012_strawberry
- 013_apple
- 014_lemon
- 015_peach
- 016_pear
- 017_orange
- 018_plum
- 019_pitcher_base
- 021_bleach_cleanser
- 024_bowl
- 025_mug
- 026_sponge
- 029_plate
- 030_fork
- 031_spoon
- 032_knife
- 033_spatula
- 035_power_drill
- 036_wood_block
- 037_scissors
- 040_large_marker
- 042_adjustable_wrench
- 043_phillips_screwdriver
- 044_flat_screwdriver
- 048_hammer
- 050_medium_clamp
- 051_large_clamp
- 052_extra_large_clamp
- 053_mini_soccer_ball
- 054_softball
- 055_baseball
- 056_tennis_ball
- 057_racquetball
- 058_golf_ball
- 061_foam_brick
- 062_dice
- 063-a_marbles
- 065-a_cups
- 070-a_colored_wood_blocks
- 072-a_toy_airplane
- 073-a_lego_duplo
- 077_rubiks_cube

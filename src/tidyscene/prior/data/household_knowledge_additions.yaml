# Additions to household_knowledge.yaml, read only by the knowledge matcher version 2
# (tidyscene/prior/knowledge.py; a weights file names its matcher, files naming none use 1 and
# so judge exactly as they were trained).
#
# How it was written: Knowledge.match was audited over the object NAMES of
# Housekeep's train split only (no annotations read, no val or test names, no commonsense-set
# object). Causes fixed in the matcher itself: a sub-phrase before another head word matched
# (knife_block -> table_knife), an embedding match to a name with another head counted in full
# (peppermint -> bell_pepper), a closed compound did not match its open spelling (coffeemaker).
# Nine plain everyday names it matched to the wrong entry are added here; their places are
# household commonsense, written by hand like every other in the table.
#
# Licence: MIT (same as the tidyscene project).
version: 2

# Packaging words: a name whose last words are these is matched by what comes before them
# (chocolate_box is chocolate, tea_can_pack is tea); any other head word is the thing itself (a
# spoon_rest is no spoon, so "spoon" before it does not match).
packaging_heads: [box, boxes, can, cans, tin, tins, pack, packs, packet, packets, bag, bags, bottle, bottles, jar, jars, carton, cartons, tub, tubs, pouch, pouches, sachet, sachets, tube, tubes]

# Names added to existing entries.
aliases:
  candy: [peppermint, fruit_snack]
  condiment_sauces: [condiment]
  frying_pan: [saute_pan]
  pot_lid: [skillet_lid]
  blender: [blender_jar]
  work_gloves: [heavy_duty_gloves]

# New entries.
objects:
  coffee_maker: {aliases: [coffee_machine, espresso_machine, filter_coffee_machine, drip_coffee_maker], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}
  knife_block: {aliases: [knife_stand, knife_holder], places: [kitchen/counter, kitchen/kitchen_cabinet, kitchen/cabinet]}

# How the household's own way (the scene's preferences) enters the language-model prompts.
# The examples become context of each receptacle -- what the person keeps there -- as the AEG
# paper puts TidyBot's seen placements into the graph as receptacle context; rules in words go
# before the object. Read by tidyscene/prefs/prompting.py; absent preferences add nothing.
kept_here: "The person keeps these here: {objects}."
rules: |-
  The person's own rules for this home (follow them where they apply):
  {rules}
rule_line: "- {rule}"

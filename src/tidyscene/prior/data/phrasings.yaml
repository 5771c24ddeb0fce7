# The zero-shot term of the prior: MiniLM cosine between a question about the object
# and an answer naming the place. Chosen by cross-validation over Housekeep's train objects
# (docs/history.md): this pair beat four others as a zero-shot ranker (house-level top-1
# 0.278 vs 0.064-0.218), and the plain answer blended better than one extended with a one-line
# description of each receptacle kind (top-1 0.586 vs 0.573 at the chosen weight).
query: "Where do you keep the {object}?"
answer: "In the {room}, in the {receptacle}."

from tidyscene.cli import main

main()

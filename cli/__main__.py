from mmode.entry import main

main()

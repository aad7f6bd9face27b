from tamp.llm.server.app import main

main()

"""Files: StC decks (read, model, write), namelists, motion files, OpenFAST .out/.outb, ElastoDyn."""

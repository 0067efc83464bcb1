"""Reading a block: block.toml and its CSV files, their validation, raw comparator
readings and interior orientation, and the image corrections of [ground]."""

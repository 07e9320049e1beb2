# a name that would send ESC sequences and a line break to a terminal and into tables
version: 2
name: "run\e[2J\nsecond line"

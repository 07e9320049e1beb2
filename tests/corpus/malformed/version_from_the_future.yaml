version: 99

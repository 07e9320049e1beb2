version: 1
controller: {type: bogus}

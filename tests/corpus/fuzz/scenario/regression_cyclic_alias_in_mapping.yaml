# a mapping that contains itself through an alias
version: 2
controller: &c
  type: chase
  inner: *c

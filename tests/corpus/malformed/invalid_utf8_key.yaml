version: 1
ÿþ: 1

# Model-name patterns to semantic classes for `autoscan world import` (docs/worlds.md).
# Each model's name, then the names of the models it is nested in, is matched against every
# pattern in turn, without regard to case; the first match gives the class, else `other`.
# Patterns are shell wildcards: * any run of characters, ? one character.
# Edit a copy and pass it with --classes FILE.
classes:
  - {pattern: "*ground*", class: ground}
  - {pattern: "*terrain*", class: ground}
  - {pattern: "*heightmap*", class: ground}
  - {pattern: "*road*", class: ground}
  - {pattern: "*bridge*", class: ground}
  - {pattern: "*tree*", class: vegetation}
  - {pattern: "*pine*", class: vegetation}
  - {pattern: "*oak*", class: vegetation}
  - {pattern: "*bush*", class: vegetation}
  - {pattern: "*shrub*", class: vegetation}
  - {pattern: "*plant*", class: vegetation}
  - {pattern: "*grass*", class: vegetation}
  - {pattern: "*house*", class: building}
  - {pattern: "*building*", class: building}
  - {pattern: "*hut*", class: building}
  - {pattern: "*shed*", class: building}
  - {pattern: "*office*", class: building}
  - {pattern: "*station*", class: building}
  - {pattern: "*wall*", class: wall}
  - {pattern: "*fence*", class: wall}
  - {pattern: "*barrier*", class: wall}
  - {pattern: "*rock*", class: rock}
  - {pattern: "*stone*", class: rock}
  - {pattern: "*boulder*", class: rock}
  - {pattern: "*pole*", class: pole}
  - {pattern: "*lamp*", class: pole}
  - {pattern: "*post*", class: pole}
  - {pattern: "*sign*", class: pole}
  - {pattern: "*car*", class: vehicle}
  - {pattern: "*truck*", class: vehicle}
  - {pattern: "*vehicle*", class: vehicle}

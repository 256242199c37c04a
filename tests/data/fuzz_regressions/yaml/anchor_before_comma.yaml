&aTjep`s/escnarios.md, "The suite")
pass- "HOTA >= 0.68"

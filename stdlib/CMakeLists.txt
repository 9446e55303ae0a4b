# stdlib: dimension-checked physics classes written in .oce (issue 3 on).

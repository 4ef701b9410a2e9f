# filled in as the parts land

innerKey    (1 2);

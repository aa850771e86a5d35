fromMore    "more";

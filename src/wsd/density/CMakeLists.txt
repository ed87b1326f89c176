wsd_add_family(density DEPS wsd_gmm)

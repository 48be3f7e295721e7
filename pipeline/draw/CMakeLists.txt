include(SaboModule)
# Map drawing with cairo (canvas, map layout, terrain and zone layers, frame, north arrow,
# scale bar), shared by build-terrain's preview and analyse's deposit and hazard maps.
sabo_module(NAME draw DEPS sabo::terrain PkgConfig::CAIRO fmt::fmt)

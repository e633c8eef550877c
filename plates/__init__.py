"""The plate catalogue (:mod:`plates.catalogue`) and the build command (:mod:`plates.build`)."""

# The adaptive loop: the size field from a solution's error, and adaptive remeshing.
target_sources(CoreTests PRIVATE Cxx/TestSizeFromSolution.cxx)
target_sources(CoreTests PRIVATE Cxx/TestAdaptiveRemesh.cxx)

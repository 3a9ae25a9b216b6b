# drag: one drag law per file and the table that selects them by name.
target_sources(dpmEngine PRIVATE beetstra.cpp diFelice.cpp dragCommon.cpp dragLaw.cpp ergunWenYu.cpp
                                 happel.cpp kochHill.cpp modifiedHappel.cpp wenYu.cpp)

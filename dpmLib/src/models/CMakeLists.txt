# models: the particle-model seam and its selection, the DT loop, one folder per model.
target_sources(dpmEngine PRIVATE particleModel.cpp simulation.cpp particleExchange.cpp modelChoice.cpp hardSphere/hardSphereModel.cpp
                                 softSphere/contactLaw.cpp softSphere/contactList.cpp softSphere/softSphereModel.cpp
                                 softSphere/softSphereState.cpp)

# particleModel auto's table, measured by studies/speedAccuracy (run.py --table), compiled in as text
set(DPM_MODEL_CHOICES ${PROJECT_SOURCE_DIR}/studies/speedAccuracy/modelChoices.csv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${DPM_MODEL_CHOICES})
file(READ ${DPM_MODEL_CHOICES} DPM_MODEL_CHOICES_TEXT)
configure_file(modelChoiceTable.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/modelChoiceTable.cpp @ONLY)
target_sources(dpmEngine PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/modelChoiceTable.cpp)

# engine: exact collisions, event queue, neighbour lists and the event-driven hard-sphere engine.
target_sources(dpmEngine PRIVATE collision.cpp engineStats.cpp eventEngine.cpp eventQueue.cpp neighbourList.cpp)

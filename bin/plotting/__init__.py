# plotting: the modules of bin/plotBed (reading a finished 2-D case, figures, bubble analysis).

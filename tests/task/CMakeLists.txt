flatslide_test(task_test SOURCES task_test.cc reward_test.cc LIBS flatslide_task)

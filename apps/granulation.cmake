# granulate: the growth analytics of thesis chapter 7 on a dpm-run result with droplets.
if(TARGET sfb_granulation)
  sfb_tool(granulate SOURCES granulate.cpp LIBS sfb::granulation sfb::schema sfb_plot)
endif()

PROGRAM = main

SRCS = code_objects/after_run_relnet_chip_spike_thresholder_codeobject.cpp code_objects/after_run_relnet_generators_spike_thresholder_codeobject.cpp code_objects/before_run_relnet_chip_fast_exc_pre_push_spikes.cpp code_objects/before_run_relnet_chip_slow_exc_pre_push_spikes.cpp code_objects/before_run_relnet_chip_sub_inh_pre_push_spikes.cpp code_objects/before_run_relnet_generators_fast_exc_pre_push_spikes.cpp code_objects/relnet_chip_fast_exc_pre_codeobject.cpp code_objects/relnet_chip_fast_exc_pre_push_spikes.cpp code_objects/relnet_chip_fast_exc_synapses_create_array_codeobject.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_1.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_2.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_3.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_4.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_5.cpp code_objects/relnet_chip_group_variable_set_conditional_codeobject_6.cpp code_objects/relnet_chip_slow_exc_pre_codeobject.cpp code_objects/relnet_chip_slow_exc_pre_push_spikes.cpp code_objects/relnet_chip_slow_exc_synapses_create_array_codeobject.cpp code_objects/relnet_chip_spike_resetter_codeobject.cpp code_objects/relnet_chip_spike_thresholder_codeobject.cpp code_objects/relnet_chip_stateupdater_codeobject.cpp code_objects/relnet_chip_sub_inh_pre_codeobject.cpp code_objects/relnet_chip_sub_inh_pre_push_spikes.cpp code_objects/relnet_chip_sub_inh_synapses_create_array_codeobject.cpp code_objects/relnet_generators_fast_exc_pre_codeobject.cpp code_objects/relnet_generators_fast_exc_pre_push_spikes.cpp code_objects/relnet_generators_fast_exc_synapses_create_array_codeobject.cpp code_objects/relnet_generators_spike_thresholder_codeobject.cpp code_objects/relnet_spikes_codeobject.cpp main.cpp network.cpp objects.cpp run.cpp synapses_classes.cpp
H_SRCS = brianlib/clocks.h brianlib/common_math.h brianlib/dynamic_array.h code_objects/after_run_relnet_chip_spike_thresholder_codeobject.h code_objects/after_run_relnet_generators_spike_thresholder_codeobject.h code_objects/before_run_relnet_chip_fast_exc_pre_push_spikes.h code_objects/before_run_relnet_chip_slow_exc_pre_push_spikes.h code_objects/before_run_relnet_chip_sub_inh_pre_push_spikes.h code_objects/before_run_relnet_generators_fast_exc_pre_push_spikes.h code_objects/relnet_chip_fast_exc_pre_codeobject.h code_objects/relnet_chip_fast_exc_pre_push_spikes.h code_objects/relnet_chip_fast_exc_synapses_create_array_codeobject.h code_objects/relnet_chip_group_variable_set_conditional_codeobject.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_1.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_2.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_3.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_4.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_5.h code_objects/relnet_chip_group_variable_set_conditional_codeobject_6.h code_objects/relnet_chip_slow_exc_pre_codeobject.h code_objects/relnet_chip_slow_exc_pre_push_spikes.h code_objects/relnet_chip_slow_exc_synapses_create_array_codeobject.h code_objects/relnet_chip_spike_resetter_codeobject.h code_objects/relnet_chip_spike_thresholder_codeobject.h code_objects/relnet_chip_stateupdater_codeobject.h code_objects/relnet_chip_sub_inh_pre_codeobject.h code_objects/relnet_chip_sub_inh_pre_push_spikes.h code_objects/relnet_chip_sub_inh_synapses_create_array_codeobject.h code_objects/relnet_generators_fast_exc_pre_codeobject.h code_objects/relnet_generators_fast_exc_pre_push_spikes.h code_objects/relnet_generators_fast_exc_synapses_create_array_codeobject.h code_objects/relnet_generators_spike_thresholder_codeobject.h code_objects/relnet_spikes_codeobject.h network.h objects.h run.h synapses_classes.h
OBJS = ${SRCS:.cpp=.o}
OBJS := ${OBJS:.c=.o}
OPTIMISATIONS = -I"/tmp/venv/include" -w -O3 -ffast-math -fno-finite-math-only -march=native -std=c++11
CXXFLAGS = -c -Wno-write-strings $(OPTIMISATIONS) -I.  
LFLAGS =  -L"/tmp/venv/lib" -Wl,--enable-new-dtags,-R"/tmp/venv/lib" 
DEPS = make.deps

all: $(PROGRAM)

.PHONY: all clean

$(PROGRAM): $(OBJS) $(DEPS) makefile
	$(CXX) $(OBJS) -o $(PROGRAM) $(LFLAGS)

clean:
	rm $(OBJS) $(PROGRAM) $(DEPS)

make.deps: $(SRCS) $(H_SRCS)
	$(CXX) $(CXXFLAGS) -MM $(SRCS) > make.deps
	
ifneq ($(wildcard $(DEPS)), )
include $(DEPS)
endif

%.o : %.cpp makefile
	$(CXX) $(CXXFLAGS) $< -o $@
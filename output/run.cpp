#include<stdlib.h>
#include "objects.h"
#include<ctime>
#include<random>

#include "code_objects/relnet_chip_fast_exc_pre_codeobject.h"
#include "code_objects/relnet_chip_fast_exc_pre_push_spikes.h"
#include "code_objects/relnet_chip_fast_exc_synapses_create_array_codeobject.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_1.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_2.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_3.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_4.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_5.h"
#include "code_objects/relnet_chip_group_variable_set_conditional_codeobject_6.h"
#include "code_objects/relnet_chip_slow_exc_pre_codeobject.h"
#include "code_objects/relnet_chip_slow_exc_pre_push_spikes.h"
#include "code_objects/relnet_chip_slow_exc_synapses_create_array_codeobject.h"
#include "code_objects/relnet_chip_spike_resetter_codeobject.h"
#include "code_objects/relnet_chip_spike_thresholder_codeobject.h"
#include "code_objects/relnet_chip_stateupdater_codeobject.h"
#include "code_objects/relnet_chip_sub_inh_pre_codeobject.h"
#include "code_objects/relnet_chip_sub_inh_pre_push_spikes.h"
#include "code_objects/relnet_chip_sub_inh_synapses_create_array_codeobject.h"
#include "code_objects/relnet_generators_fast_exc_pre_codeobject.h"
#include "code_objects/relnet_generators_fast_exc_pre_push_spikes.h"
#include "code_objects/relnet_generators_fast_exc_synapses_create_array_codeobject.h"
#include "code_objects/relnet_generators_spike_thresholder_codeobject.h"
#include "code_objects/relnet_spikes_codeobject.h"


void brian_start()
{
	_init_arrays();
	_load_arrays();
	// Initialize clocks (link timestep and dt to the respective arrays)
    brian::defaultclock.timestep = brian::_array_defaultclock_timestep;
    brian::defaultclock.dt = brian::_array_defaultclock_dt;
    brian::defaultclock.t = brian::_array_defaultclock_t;
    brian::relnet_chip_clock.timestep = brian::_array_relnet_chip_clock_timestep;
    brian::relnet_chip_clock.dt = brian::_array_relnet_chip_clock_dt;
    brian::relnet_chip_clock.t = brian::_array_relnet_chip_clock_t;
    brian::relnet_generators_clock.timestep = brian::_array_relnet_generators_clock_timestep;
    brian::relnet_generators_clock.dt = brian::_array_relnet_generators_clock_dt;
    brian::relnet_generators_clock.t = brian::_array_relnet_generators_clock_t;
}

void brian_end()
{
	_write_arrays();
	_dealloc_arrays();
}



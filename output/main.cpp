#include <stdlib.h>
#include "objects.h"
#include <csignal>
#include <ctime>
#include <time.h>

#include "run.h"
#include "brianlib/common_math.h"

#include "code_objects/relnet_chip_fast_exc_pre_codeobject.h"
#include "code_objects/relnet_chip_fast_exc_pre_push_spikes.h"
#include "code_objects/before_run_relnet_chip_fast_exc_pre_push_spikes.h"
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
#include "code_objects/before_run_relnet_chip_slow_exc_pre_push_spikes.h"
#include "code_objects/relnet_chip_slow_exc_synapses_create_array_codeobject.h"
#include "code_objects/relnet_chip_spike_resetter_codeobject.h"
#include "code_objects/relnet_chip_spike_thresholder_codeobject.h"
#include "code_objects/after_run_relnet_chip_spike_thresholder_codeobject.h"
#include "code_objects/relnet_chip_stateupdater_codeobject.h"
#include "code_objects/relnet_chip_sub_inh_pre_codeobject.h"
#include "code_objects/relnet_chip_sub_inh_pre_push_spikes.h"
#include "code_objects/before_run_relnet_chip_sub_inh_pre_push_spikes.h"
#include "code_objects/relnet_chip_sub_inh_synapses_create_array_codeobject.h"
#include "code_objects/relnet_generators_fast_exc_pre_codeobject.h"
#include "code_objects/relnet_generators_fast_exc_pre_push_spikes.h"
#include "code_objects/before_run_relnet_generators_fast_exc_pre_push_spikes.h"
#include "code_objects/relnet_generators_fast_exc_synapses_create_array_codeobject.h"
#include "code_objects/relnet_generators_spike_thresholder_codeobject.h"
#include "code_objects/after_run_relnet_generators_spike_thresholder_codeobject.h"
#include "code_objects/relnet_spikes_codeobject.h"


#include <iostream>
#include <fstream>
#include <string>




void set_from_command_line(const std::vector<std::string> args)
{
    for (const auto& arg : args) {
		// Split into two parts
		size_t equal_sign = arg.find("=");
		auto name = arg.substr(0, equal_sign);
		auto value = arg.substr(equal_sign + 1, arg.length());
		brian::set_variable_by_name(name, value);
	}
}

void _int_handler(int signal_num) {
	if (Network::_globally_running && !Network::_globally_stopped) {
		Network::_globally_stopped = true;
	} else {
		std::signal(signal_num, SIG_DFL);
		std::raise(signal_num);
	}
}

int main(int argc, char **argv)
{
	std::signal(SIGINT, _int_handler);
	std::random_device _rd;
	std::vector<std::string> args(argv + 1, argv + argc);
	if (args.size() >=2 && args[0] == "--results_dir")
	{
		brian::results_dir = args[1];
		#ifdef DEBUG
		std::cout << "Setting results dir to '" << brian::results_dir << "'" << std::endl;
		#endif
		args.erase(args.begin(), args.begin()+2);
	}
        

	brian_start();
        

	{
		using namespace brian;

		
                
        _array_defaultclock_dt[0] = 0.0001;
        _array_defaultclock_dt[0] = 0.0001;
        _array_defaultclock_dt[0] = 0.0001;
        _array_relnet_chip_clock_dt[0] = 0.0001;
        _array_relnet_chip_clock_dt[0] = 0.0001;
        
                        
                        for(int i=0; i<_num__array_relnet_chip_lastspike; i++)
                        {
                            _array_relnet_chip_lastspike[i] = - 10000.0;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_not_refractory; i++)
                        {
                            _array_relnet_chip_not_refractory[i] = true;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_mem; i++)
                        {
                            _array_relnet_chip_Itau_mem[i] = _static_array__array_relnet_chip_Itau_mem[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Ith_mem; i++)
                        {
                            _array_relnet_chip_Ith_mem[i] = _static_array__array_relnet_chip_Ith_mem[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iagain; i++)
                        {
                            _array_relnet_chip_Iagain[i] = _static_array__array_relnet_chip_Iagain[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iath; i++)
                        {
                            _array_relnet_chip_Iath[i] = _static_array__array_relnet_chip_Iath[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Ianorm; i++)
                        {
                            _array_relnet_chip_Ianorm[i] = _static_array__array_relnet_chip_Ianorm[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Ispkthr; i++)
                        {
                            _array_relnet_chip_Ispkthr[i] = _static_array__array_relnet_chip_Ispkthr[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Ireset; i++)
                        {
                            _array_relnet_chip_Ireset[i] = _static_array__array_relnet_chip_Ireset[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_I_refr; i++)
                        {
                            _array_relnet_chip_I_refr[i] = _static_array__array_relnet_chip_I_refr[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_ahp; i++)
                        {
                            _array_relnet_chip_Itau_ahp[i] = _static_array__array_relnet_chip_Itau_ahp[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iw_ahp; i++)
                        {
                            _array_relnet_chip_Iw_ahp[i] = _static_array__array_relnet_chip_Iw_ahp[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Inmda_thr; i++)
                        {
                            _array_relnet_chip_Inmda_thr[i] = _static_array__array_relnet_chip_Inmda_thr[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_fast_exc; i++)
                        {
                            _array_relnet_chip_Itau_fast_exc[i] = _static_array__array_relnet_chip_Itau_fast_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_slow_exc; i++)
                        {
                            _array_relnet_chip_Itau_slow_exc[i] = _static_array__array_relnet_chip_Itau_slow_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_sub_inh; i++)
                        {
                            _array_relnet_chip_Itau_sub_inh[i] = _static_array__array_relnet_chip_Itau_sub_inh[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Itau_shunt_inh; i++)
                        {
                            _array_relnet_chip_Itau_shunt_inh[i] = _static_array__array_relnet_chip_Itau_shunt_inh[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iw_fast_exc; i++)
                        {
                            _array_relnet_chip_Iw_fast_exc[i] = _static_array__array_relnet_chip_Iw_fast_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iw_slow_exc; i++)
                        {
                            _array_relnet_chip_Iw_slow_exc[i] = _static_array__array_relnet_chip_Iw_slow_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iw_sub_inh; i++)
                        {
                            _array_relnet_chip_Iw_sub_inh[i] = _static_array__array_relnet_chip_Iw_sub_inh[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iw_shunt_inh; i++)
                        {
                            _array_relnet_chip_Iw_shunt_inh[i] = _static_array__array_relnet_chip_Iw_shunt_inh[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Cmem; i++)
                        {
                            _array_relnet_chip_Cmem[i] = _static_array__array_relnet_chip_Cmem[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_ahp; i++)
                        {
                            _array_relnet_chip_C_ahp[i] = _static_array__array_relnet_chip_C_ahp[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_refr; i++)
                        {
                            _array_relnet_chip_C_refr[i] = _static_array__array_relnet_chip_C_refr[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_fast_exc; i++)
                        {
                            _array_relnet_chip_C_fast_exc[i] = _static_array__array_relnet_chip_C_fast_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_slow_exc; i++)
                        {
                            _array_relnet_chip_C_slow_exc[i] = _static_array__array_relnet_chip_C_slow_exc[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_sub_inh; i++)
                        {
                            _array_relnet_chip_C_sub_inh[i] = _static_array__array_relnet_chip_C_sub_inh[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_C_shunt_inh; i++)
                        {
                            _array_relnet_chip_C_shunt_inh[i] = _static_array__array_relnet_chip_C_shunt_inh[i];
                        }
                        
        _run_relnet_chip_group_variable_set_conditional_codeobject();
        _run_relnet_chip_group_variable_set_conditional_codeobject_1();
        _run_relnet_chip_group_variable_set_conditional_codeobject_2();
        _run_relnet_chip_group_variable_set_conditional_codeobject_3();
        _run_relnet_chip_group_variable_set_conditional_codeobject_4();
        _run_relnet_chip_group_variable_set_conditional_codeobject_5();
        _run_relnet_chip_group_variable_set_conditional_codeobject_6();
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Imem; i++)
                        {
                            _array_relnet_chip_Imem[i] = 5e-13;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_Iahp; i++)
                        {
                            _array_relnet_chip_Iahp[i] = 5e-13;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_I_fast_exc; i++)
                        {
                            _array_relnet_chip_I_fast_exc[i] = 5e-13;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_I_slow_exc; i++)
                        {
                            _array_relnet_chip_I_slow_exc[i] = 5e-13;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_I_sub_inh; i++)
                        {
                            _array_relnet_chip_I_sub_inh[i] = 5e-13;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_I_shunt_inh; i++)
                        {
                            _array_relnet_chip_I_shunt_inh[i] = 5e-13;
                        }
                        
        _array_relnet_generators_clock_dt[0] = 0.0001;
        _array_relnet_generators_clock_dt[0] = 0.0001;
        
                        
                        for(int i=0; i<_num__array_relnet_generators_rates; i++)
                        {
                            _array_relnet_generators_rates[i] = 0.0;
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_fast_exc_sources; i++)
                        {
                            _array_relnet_chip_fast_exc_sources[i] = _static_array__array_relnet_chip_fast_exc_sources[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_fast_exc_targets; i++)
                        {
                            _array_relnet_chip_fast_exc_targets[i] = _static_array__array_relnet_chip_fast_exc_targets[i];
                        }
                        
        _run_relnet_chip_fast_exc_synapses_create_array_codeobject();
        
                        
                        for(int i=0; i<_dynamic_array_relnet_chip_fast_exc_multiplicity.size(); i++)
                        {
                            _dynamic_array_relnet_chip_fast_exc_multiplicity[i] = _static_array__dynamic_array_relnet_chip_fast_exc_multiplicity[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_slow_exc_sources; i++)
                        {
                            _array_relnet_chip_slow_exc_sources[i] = _static_array__array_relnet_chip_slow_exc_sources[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_slow_exc_targets; i++)
                        {
                            _array_relnet_chip_slow_exc_targets[i] = _static_array__array_relnet_chip_slow_exc_targets[i];
                        }
                        
        _run_relnet_chip_slow_exc_synapses_create_array_codeobject();
        
                        
                        for(int i=0; i<_dynamic_array_relnet_chip_slow_exc_multiplicity.size(); i++)
                        {
                            _dynamic_array_relnet_chip_slow_exc_multiplicity[i] = _static_array__dynamic_array_relnet_chip_slow_exc_multiplicity[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_sub_inh_sources; i++)
                        {
                            _array_relnet_chip_sub_inh_sources[i] = _static_array__array_relnet_chip_sub_inh_sources[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_chip_sub_inh_targets; i++)
                        {
                            _array_relnet_chip_sub_inh_targets[i] = _static_array__array_relnet_chip_sub_inh_targets[i];
                        }
                        
        _run_relnet_chip_sub_inh_synapses_create_array_codeobject();
        
                        
                        for(int i=0; i<_dynamic_array_relnet_chip_sub_inh_multiplicity.size(); i++)
                        {
                            _dynamic_array_relnet_chip_sub_inh_multiplicity[i] = _static_array__dynamic_array_relnet_chip_sub_inh_multiplicity[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_generators_fast_exc_sources; i++)
                        {
                            _array_relnet_generators_fast_exc_sources[i] = _static_array__array_relnet_generators_fast_exc_sources[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_generators_fast_exc_targets; i++)
                        {
                            _array_relnet_generators_fast_exc_targets[i] = _static_array__array_relnet_generators_fast_exc_targets[i];
                        }
                        
        _run_relnet_generators_fast_exc_synapses_create_array_codeobject();
        
                        
                        for(int i=0; i<_dynamic_array_relnet_generators_fast_exc_multiplicity.size(); i++)
                        {
                            _dynamic_array_relnet_generators_fast_exc_multiplicity[i] = _static_array__dynamic_array_relnet_generators_fast_exc_multiplicity[i];
                        }
                        
        
                        
                        for(int i=0; i<_num__array_relnet_generators_rates; i++)
                        {
                            _array_relnet_generators_rates[i] = _static_array__array_relnet_generators_rates[i];
                        }
                        
        _array_relnet_generators_clock_timestep[0] = 0;
        _array_relnet_generators_clock_t[0] = 0.0;
        _array_defaultclock_timestep[0] = 0;
        _array_defaultclock_t[0] = 0.0;
        _array_relnet_chip_clock_timestep[0] = 0;
        _array_relnet_chip_clock_t[0] = 0.0;
        _before_run_relnet_chip_fast_exc_pre_push_spikes();
        _before_run_relnet_chip_slow_exc_pre_push_spikes();
        _before_run_relnet_chip_sub_inh_pre_push_spikes();
        _before_run_relnet_generators_fast_exc_pre_push_spikes();
        relnet_network.clear();
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_stateupdater_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_spike_thresholder_codeobject);
        relnet_network.add(&relnet_generators_clock, _run_relnet_generators_spike_thresholder_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_spikes_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_fast_exc_pre_push_spikes);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_fast_exc_pre_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_slow_exc_pre_push_spikes);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_slow_exc_pre_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_sub_inh_pre_push_spikes);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_sub_inh_pre_codeobject);
        relnet_network.add(&relnet_generators_clock, _run_relnet_generators_fast_exc_pre_push_spikes);
        relnet_network.add(&relnet_generators_clock, _run_relnet_generators_fast_exc_pre_codeobject);
        relnet_network.add(&relnet_chip_clock, _run_relnet_chip_spike_resetter_codeobject);
        relnet_network.add(&defaultclock, NULL);
        set_from_command_line(args);
        relnet_network.run(5.0, NULL, 10.0);
        _after_run_relnet_chip_spike_thresholder_codeobject();
        _after_run_relnet_generators_spike_thresholder_codeobject();
        #ifdef DEBUG
        _debugmsg_relnet_spikes_codeobject();
        #endif
        
        #ifdef DEBUG
        _debugmsg_relnet_chip_fast_exc_pre_codeobject();
        #endif
        
        #ifdef DEBUG
        _debugmsg_relnet_chip_slow_exc_pre_codeobject();
        #endif
        
        #ifdef DEBUG
        _debugmsg_relnet_chip_sub_inh_pre_codeobject();
        #endif
        
        #ifdef DEBUG
        _debugmsg_relnet_generators_fast_exc_pre_codeobject();
        #endif

	}
        

	brian_end();
        

	return 0;
}

#ifndef _BRIAN_OBJECTS_H
#define _BRIAN_OBJECTS_H

#include "synapses_classes.h"
#include "brianlib/clocks.h"
#include "brianlib/dynamic_array.h"
#include "brianlib/stdint_compat.h"
#include "network.h"
#include<random>
#include<vector>


namespace brian {

extern std::string results_dir;

class RandomGenerator {
    private:
        std::mt19937 gen;
        double stored_gauss;
        bool has_stored_gauss = false;
    public:
        RandomGenerator() {
            seed();
        }
        void seed() {
            std::random_device rd;
            gen.seed(rd());
            has_stored_gauss = false;
        }
        void seed(unsigned long seed) {
            gen.seed(seed);
            has_stored_gauss = false;
        }
        double rand() {
            /* shifts : 67108864 = 0x4000000, 9007199254740992 = 0x20000000000000 */
            const long a = gen() >> 5;
            const long b = gen() >> 6;
            return (a * 67108864.0 + b) / 9007199254740992.0;
        }

        double randn() {
            if (has_stored_gauss) {
                const double tmp = stored_gauss;
                has_stored_gauss = false;
                return tmp;
            }
            else {
                double f, x1, x2, r2;

                do {
                    x1 = 2.0*rand() - 1.0;
                    x2 = 2.0*rand() - 1.0;
                    r2 = x1*x1 + x2*x2;
                }
                while (r2 >= 1.0 || r2 == 0.0);

                /* Box-Muller transform */
                f = sqrt(-2.0*log(r2)/r2);
                /* Keep for next call */
                stored_gauss = f*x1;
                has_stored_gauss = true;
                return f*x2;
            }
        }
};

// In OpenMP we need one state per thread
extern std::vector< RandomGenerator > _random_generators;

//////////////// clocks ///////////////////
extern Clock defaultclock;
extern Clock relnet_chip_clock;
extern Clock relnet_generators_clock;

//////////////// networks /////////////////
extern Network relnet_network;



void set_variable_by_name(std::string, std::string);

//////////////// dynamic arrays ///////////
extern std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc__synaptic_post;
extern std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc__synaptic_pre;
extern std::vector<double> _dynamic_array_relnet_chip_fast_exc_delay;
extern std::vector<double> _dynamic_array_relnet_chip_fast_exc_multiplicity;
extern std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc_N_incoming;
extern std::vector<int32_t> _dynamic_array_relnet_chip_fast_exc_N_outgoing;
extern std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc__synaptic_post;
extern std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc__synaptic_pre;
extern std::vector<double> _dynamic_array_relnet_chip_slow_exc_delay;
extern std::vector<double> _dynamic_array_relnet_chip_slow_exc_multiplicity;
extern std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc_N_incoming;
extern std::vector<int32_t> _dynamic_array_relnet_chip_slow_exc_N_outgoing;
extern std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh__synaptic_post;
extern std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh__synaptic_pre;
extern std::vector<double> _dynamic_array_relnet_chip_sub_inh_delay;
extern std::vector<double> _dynamic_array_relnet_chip_sub_inh_multiplicity;
extern std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh_N_incoming;
extern std::vector<int32_t> _dynamic_array_relnet_chip_sub_inh_N_outgoing;
extern std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc__synaptic_post;
extern std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc__synaptic_pre;
extern std::vector<double> _dynamic_array_relnet_generators_fast_exc_delay;
extern std::vector<double> _dynamic_array_relnet_generators_fast_exc_multiplicity;
extern std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc_N_incoming;
extern std::vector<int32_t> _dynamic_array_relnet_generators_fast_exc_N_outgoing;
extern std::vector<int32_t> _dynamic_array_relnet_spikes_i;
extern std::vector<double> _dynamic_array_relnet_spikes_t;

//////////////// arrays ///////////////////
extern double *_array_defaultclock_dt;
extern const int _num__array_defaultclock_dt;
extern double *_array_defaultclock_t;
extern const int _num__array_defaultclock_t;
extern int64_t *_array_defaultclock_timestep;
extern const int _num__array_defaultclock_timestep;
extern int32_t *_array_relnet_chip__spikespace;
extern const int _num__array_relnet_chip__spikespace;
extern double *_array_relnet_chip_C_ahp;
extern const int _num__array_relnet_chip_C_ahp;
extern double *_array_relnet_chip_C_fast_exc;
extern const int _num__array_relnet_chip_C_fast_exc;
extern double *_array_relnet_chip_C_refr;
extern const int _num__array_relnet_chip_C_refr;
extern double *_array_relnet_chip_C_shunt_inh;
extern const int _num__array_relnet_chip_C_shunt_inh;
extern double *_array_relnet_chip_C_slow_exc;
extern const int _num__array_relnet_chip_C_slow_exc;
extern double *_array_relnet_chip_C_sub_inh;
extern const int _num__array_relnet_chip_C_sub_inh;
extern double *_array_relnet_chip_clock_dt;
extern const int _num__array_relnet_chip_clock_dt;
extern double *_array_relnet_chip_clock_t;
extern const int _num__array_relnet_chip_clock_t;
extern int64_t *_array_relnet_chip_clock_timestep;
extern const int _num__array_relnet_chip_clock_timestep;
extern double *_array_relnet_chip_Cmem;
extern const int _num__array_relnet_chip_Cmem;
extern int32_t *_array_relnet_chip_fast_exc_N;
extern const int _num__array_relnet_chip_fast_exc_N;
extern int32_t *_array_relnet_chip_fast_exc_sources;
extern const int _num__array_relnet_chip_fast_exc_sources;
extern int32_t *_array_relnet_chip_fast_exc_targets;
extern const int _num__array_relnet_chip_fast_exc_targets;
extern int32_t *_array_relnet_chip_i;
extern const int _num__array_relnet_chip_i;
extern double *_array_relnet_chip_I_fast_exc;
extern const int _num__array_relnet_chip_I_fast_exc;
extern double *_array_relnet_chip_I_refr;
extern const int _num__array_relnet_chip_I_refr;
extern double *_array_relnet_chip_I_shunt_inh;
extern const int _num__array_relnet_chip_I_shunt_inh;
extern double *_array_relnet_chip_I_slow_exc;
extern const int _num__array_relnet_chip_I_slow_exc;
extern double *_array_relnet_chip_I_sub_inh;
extern const int _num__array_relnet_chip_I_sub_inh;
extern double *_array_relnet_chip_Iagain;
extern const int _num__array_relnet_chip_Iagain;
extern double *_array_relnet_chip_Iahp;
extern const int _num__array_relnet_chip_Iahp;
extern double *_array_relnet_chip_Ianorm;
extern const int _num__array_relnet_chip_Ianorm;
extern double *_array_relnet_chip_Iath;
extern const int _num__array_relnet_chip_Iath;
extern double *_array_relnet_chip_Idc;
extern const int _num__array_relnet_chip_Idc;
extern double *_array_relnet_chip_Imem;
extern const int _num__array_relnet_chip_Imem;
extern double *_array_relnet_chip_Inmda_thr;
extern const int _num__array_relnet_chip_Inmda_thr;
extern double *_array_relnet_chip_Ireset;
extern const int _num__array_relnet_chip_Ireset;
extern double *_array_relnet_chip_Ispkthr;
extern const int _num__array_relnet_chip_Ispkthr;
extern double *_array_relnet_chip_Itau_ahp;
extern const int _num__array_relnet_chip_Itau_ahp;
extern double *_array_relnet_chip_Itau_fast_exc;
extern const int _num__array_relnet_chip_Itau_fast_exc;
extern double *_array_relnet_chip_Itau_mem;
extern const int _num__array_relnet_chip_Itau_mem;
extern double *_array_relnet_chip_Itau_shunt_inh;
extern const int _num__array_relnet_chip_Itau_shunt_inh;
extern double *_array_relnet_chip_Itau_slow_exc;
extern const int _num__array_relnet_chip_Itau_slow_exc;
extern double *_array_relnet_chip_Itau_sub_inh;
extern const int _num__array_relnet_chip_Itau_sub_inh;
extern double *_array_relnet_chip_Ith_mem;
extern const int _num__array_relnet_chip_Ith_mem;
extern double *_array_relnet_chip_Iw_ahp;
extern const int _num__array_relnet_chip_Iw_ahp;
extern double *_array_relnet_chip_Iw_fast_exc;
extern const int _num__array_relnet_chip_Iw_fast_exc;
extern double *_array_relnet_chip_Iw_shunt_inh;
extern const int _num__array_relnet_chip_Iw_shunt_inh;
extern double *_array_relnet_chip_Iw_slow_exc;
extern const int _num__array_relnet_chip_Iw_slow_exc;
extern double *_array_relnet_chip_Iw_sub_inh;
extern const int _num__array_relnet_chip_Iw_sub_inh;
extern double *_array_relnet_chip_lastspike;
extern const int _num__array_relnet_chip_lastspike;
extern char *_array_relnet_chip_not_refractory;
extern const int _num__array_relnet_chip_not_refractory;
extern int32_t *_array_relnet_chip_slow_exc_N;
extern const int _num__array_relnet_chip_slow_exc_N;
extern int32_t *_array_relnet_chip_slow_exc_sources;
extern const int _num__array_relnet_chip_slow_exc_sources;
extern int32_t *_array_relnet_chip_slow_exc_targets;
extern const int _num__array_relnet_chip_slow_exc_targets;
extern int32_t *_array_relnet_chip_sub_inh_N;
extern const int _num__array_relnet_chip_sub_inh_N;
extern int32_t *_array_relnet_chip_sub_inh_sources;
extern const int _num__array_relnet_chip_sub_inh_sources;
extern int32_t *_array_relnet_chip_sub_inh_targets;
extern const int _num__array_relnet_chip_sub_inh_targets;
extern int32_t *_array_relnet_chip_subgroup_10__sub_idx;
extern const int _num__array_relnet_chip_subgroup_10__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_11__sub_idx;
extern const int _num__array_relnet_chip_subgroup_11__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_12__sub_idx;
extern const int _num__array_relnet_chip_subgroup_12__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_13__sub_idx;
extern const int _num__array_relnet_chip_subgroup_13__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_1__sub_idx;
extern const int _num__array_relnet_chip_subgroup_1__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_2__sub_idx;
extern const int _num__array_relnet_chip_subgroup_2__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_3__sub_idx;
extern const int _num__array_relnet_chip_subgroup_3__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_4__sub_idx;
extern const int _num__array_relnet_chip_subgroup_4__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_5__sub_idx;
extern const int _num__array_relnet_chip_subgroup_5__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_6__sub_idx;
extern const int _num__array_relnet_chip_subgroup_6__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_7__sub_idx;
extern const int _num__array_relnet_chip_subgroup_7__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_8__sub_idx;
extern const int _num__array_relnet_chip_subgroup_8__sub_idx;
extern int32_t *_array_relnet_chip_subgroup_9__sub_idx;
extern const int _num__array_relnet_chip_subgroup_9__sub_idx;
extern int32_t *_array_relnet_chip_subgroup__sub_idx;
extern const int _num__array_relnet_chip_subgroup__sub_idx;
extern double *_array_relnet_chip_t_refr;
extern const int _num__array_relnet_chip_t_refr;
extern double *_array_relnet_chip_tau_ahp;
extern const int _num__array_relnet_chip_tau_ahp;
extern double *_array_relnet_chip_tau_fast_exc;
extern const int _num__array_relnet_chip_tau_fast_exc;
extern double *_array_relnet_chip_tau_mem;
extern const int _num__array_relnet_chip_tau_mem;
extern double *_array_relnet_chip_tau_shunt_inh;
extern const int _num__array_relnet_chip_tau_shunt_inh;
extern double *_array_relnet_chip_tau_slow_exc;
extern const int _num__array_relnet_chip_tau_slow_exc;
extern double *_array_relnet_chip_tau_sub_inh;
extern const int _num__array_relnet_chip_tau_sub_inh;
extern int32_t *_array_relnet_generators__spikespace;
extern const int _num__array_relnet_generators__spikespace;
extern double *_array_relnet_generators_clock_dt;
extern const int _num__array_relnet_generators_clock_dt;
extern double *_array_relnet_generators_clock_t;
extern const int _num__array_relnet_generators_clock_t;
extern int64_t *_array_relnet_generators_clock_timestep;
extern const int _num__array_relnet_generators_clock_timestep;
extern int32_t *_array_relnet_generators_fast_exc_N;
extern const int _num__array_relnet_generators_fast_exc_N;
extern int32_t *_array_relnet_generators_fast_exc_sources;
extern const int _num__array_relnet_generators_fast_exc_sources;
extern int32_t *_array_relnet_generators_fast_exc_targets;
extern const int _num__array_relnet_generators_fast_exc_targets;
extern int32_t *_array_relnet_generators_i;
extern const int _num__array_relnet_generators_i;
extern double *_array_relnet_generators_rates;
extern const int _num__array_relnet_generators_rates;
extern int32_t *_array_relnet_spikes__source_idx;
extern const int _num__array_relnet_spikes__source_idx;
extern int32_t *_array_relnet_spikes_count;
extern const int _num__array_relnet_spikes_count;
extern int32_t *_array_relnet_spikes_N;
extern const int _num__array_relnet_spikes_N;

//////////////// dynamic arrays 2d /////////

/////////////// static arrays /////////////
extern double *_static_array__array_relnet_chip_C_ahp;
extern const int _num__static_array__array_relnet_chip_C_ahp;
extern double *_static_array__array_relnet_chip_C_fast_exc;
extern const int _num__static_array__array_relnet_chip_C_fast_exc;
extern double *_static_array__array_relnet_chip_C_refr;
extern const int _num__static_array__array_relnet_chip_C_refr;
extern double *_static_array__array_relnet_chip_C_shunt_inh;
extern const int _num__static_array__array_relnet_chip_C_shunt_inh;
extern double *_static_array__array_relnet_chip_C_slow_exc;
extern const int _num__static_array__array_relnet_chip_C_slow_exc;
extern double *_static_array__array_relnet_chip_C_sub_inh;
extern const int _num__static_array__array_relnet_chip_C_sub_inh;
extern double *_static_array__array_relnet_chip_Cmem;
extern const int _num__static_array__array_relnet_chip_Cmem;
extern int32_t *_static_array__array_relnet_chip_fast_exc_sources;
extern const int _num__static_array__array_relnet_chip_fast_exc_sources;
extern int32_t *_static_array__array_relnet_chip_fast_exc_targets;
extern const int _num__static_array__array_relnet_chip_fast_exc_targets;
extern double *_static_array__array_relnet_chip_I_refr;
extern const int _num__static_array__array_relnet_chip_I_refr;
extern double *_static_array__array_relnet_chip_Iagain;
extern const int _num__static_array__array_relnet_chip_Iagain;
extern double *_static_array__array_relnet_chip_Ianorm;
extern const int _num__static_array__array_relnet_chip_Ianorm;
extern double *_static_array__array_relnet_chip_Iath;
extern const int _num__static_array__array_relnet_chip_Iath;
extern double *_static_array__array_relnet_chip_Inmda_thr;
extern const int _num__static_array__array_relnet_chip_Inmda_thr;
extern double *_static_array__array_relnet_chip_Ireset;
extern const int _num__static_array__array_relnet_chip_Ireset;
extern double *_static_array__array_relnet_chip_Ispkthr;
extern const int _num__static_array__array_relnet_chip_Ispkthr;
extern double *_static_array__array_relnet_chip_Itau_ahp;
extern const int _num__static_array__array_relnet_chip_Itau_ahp;
extern double *_static_array__array_relnet_chip_Itau_fast_exc;
extern const int _num__static_array__array_relnet_chip_Itau_fast_exc;
extern double *_static_array__array_relnet_chip_Itau_mem;
extern const int _num__static_array__array_relnet_chip_Itau_mem;
extern double *_static_array__array_relnet_chip_Itau_shunt_inh;
extern const int _num__static_array__array_relnet_chip_Itau_shunt_inh;
extern double *_static_array__array_relnet_chip_Itau_slow_exc;
extern const int _num__static_array__array_relnet_chip_Itau_slow_exc;
extern double *_static_array__array_relnet_chip_Itau_sub_inh;
extern const int _num__static_array__array_relnet_chip_Itau_sub_inh;
extern double *_static_array__array_relnet_chip_Ith_mem;
extern const int _num__static_array__array_relnet_chip_Ith_mem;
extern double *_static_array__array_relnet_chip_Iw_ahp;
extern const int _num__static_array__array_relnet_chip_Iw_ahp;
extern double *_static_array__array_relnet_chip_Iw_fast_exc;
extern const int _num__static_array__array_relnet_chip_Iw_fast_exc;
extern double *_static_array__array_relnet_chip_Iw_shunt_inh;
extern const int _num__static_array__array_relnet_chip_Iw_shunt_inh;
extern double *_static_array__array_relnet_chip_Iw_slow_exc;
extern const int _num__static_array__array_relnet_chip_Iw_slow_exc;
extern double *_static_array__array_relnet_chip_Iw_sub_inh;
extern const int _num__static_array__array_relnet_chip_Iw_sub_inh;
extern int32_t *_static_array__array_relnet_chip_slow_exc_sources;
extern const int _num__static_array__array_relnet_chip_slow_exc_sources;
extern int32_t *_static_array__array_relnet_chip_slow_exc_targets;
extern const int _num__static_array__array_relnet_chip_slow_exc_targets;
extern int32_t *_static_array__array_relnet_chip_sub_inh_sources;
extern const int _num__static_array__array_relnet_chip_sub_inh_sources;
extern int32_t *_static_array__array_relnet_chip_sub_inh_targets;
extern const int _num__static_array__array_relnet_chip_sub_inh_targets;
extern int32_t *_static_array__array_relnet_generators_fast_exc_sources;
extern const int _num__static_array__array_relnet_generators_fast_exc_sources;
extern int32_t *_static_array__array_relnet_generators_fast_exc_targets;
extern const int _num__static_array__array_relnet_generators_fast_exc_targets;
extern double *_static_array__array_relnet_generators_rates;
extern const int _num__static_array__array_relnet_generators_rates;
extern double *_static_array__dynamic_array_relnet_chip_fast_exc_multiplicity;
extern const int _num__static_array__dynamic_array_relnet_chip_fast_exc_multiplicity;
extern double *_static_array__dynamic_array_relnet_chip_slow_exc_multiplicity;
extern const int _num__static_array__dynamic_array_relnet_chip_slow_exc_multiplicity;
extern double *_static_array__dynamic_array_relnet_chip_sub_inh_multiplicity;
extern const int _num__static_array__dynamic_array_relnet_chip_sub_inh_multiplicity;
extern double *_static_array__dynamic_array_relnet_generators_fast_exc_multiplicity;
extern const int _num__static_array__dynamic_array_relnet_generators_fast_exc_multiplicity;

//////////////// synapses /////////////////
// relnet_chip_fast_exc
extern SynapticPathway relnet_chip_fast_exc_pre;
// relnet_chip_slow_exc
extern SynapticPathway relnet_chip_slow_exc_pre;
// relnet_chip_sub_inh
extern SynapticPathway relnet_chip_sub_inh_pre;
// relnet_generators_fast_exc
extern SynapticPathway relnet_generators_fast_exc_pre;

// Profiling information for each code object
}

void _init_arrays();
void _load_arrays();
void _write_arrays();
void _dealloc_arrays();

#endif



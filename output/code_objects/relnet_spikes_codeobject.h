#ifndef _INCLUDED_relnet_spikes_codeobject
#define _INCLUDED_relnet_spikes_codeobject

void _run_relnet_spikes_codeobject();

void _debugmsg_relnet_spikes_codeobject();

#endif

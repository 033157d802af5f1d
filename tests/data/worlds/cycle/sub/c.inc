# back up to the world: a cycle
   include "../a.world"

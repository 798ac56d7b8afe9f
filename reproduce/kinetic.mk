# reproduce-fig04 .. fig09 (added by the kinetic module's author)

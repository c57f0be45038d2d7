# The IvP helm: decision domain and weighted argmax.
convoy_test(test_helm test_helm.cpp convoy_helm)

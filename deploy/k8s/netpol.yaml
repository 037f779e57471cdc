# Who may connect to graspd's pods: gRPC (50051) only from pods labelled
# graspd.io/client: "true" in any namespace (clients still need TLS and a
# token, docs/security.md) and the batch Job of this namespace; metrics (9464)
# only from the namespace "monitoring". Everything else is dropped. The probes
# are exec probes inside the pod and need no rule.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: graspd
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: graspd
      app.kubernetes.io/component: server
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - namespaceSelector: {}
          podSelector:
            matchLabels:
              graspd.io/client: "true"
        - podSelector:
            matchLabels:
              app.kubernetes.io/name: graspd
              app.kubernetes.io/component: batch
      ports:
        - port: grpc
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
      ports:
        - port: metrics
          protocol: TCP
